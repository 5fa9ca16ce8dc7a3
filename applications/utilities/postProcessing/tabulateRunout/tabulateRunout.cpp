// tabulateRunout: the final run-out of every case of a parametric study (PGA sweep, particle
// convergence) in one table and one plot -> postProcessing/runoutTable/ of the study case.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/FoamFile.hpp"
#include "postProcessing/RunoutTable.hpp"

#include <iostream>

using namespace periSlide;

int main(int argc, char** argv)
{
    return runApplication("tabulateRunout", [&] {
        ArgumentParser args("tabulateRunout",
                            "Final run-out of each case of a study against its parameter: reads the cases listed in\n"
                            "system/tabulateRunoutDict (folders relative to the study case) and their\n"
                            "postProcessing/runout/runoutSummary (computeRunout); writes\n"
                            "postProcessing/runoutTable/runoutTable.dat and runoutTable.png.");
        args.addDictOption("tabulateRunoutDict");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        std::cout << "Reading " << args.dictPath().string() << "\n";
        const Dictionary dict = readDictionaryFile(args.dictPath());
        const RunoutTableSpec spec = RunoutTableSpec::read(dict);
        dict.checkAllKeysUsed("tabulateRunout");
        std::cout << "Parameter " << spec.axisLabel() << ", " << spec.cases.size() << " cases\n\n";

        const RunoutTable table = collectRunoutTable(args.casePath(), spec, std::cout);
        std::cout << "\n";
        printRunoutTable(std::cout, table);
        std::cout << "\n";
        writeRunoutTable(args.casePath(), table, std::cout);
        std::cout << "End\n";
        return 0;
    });
}
