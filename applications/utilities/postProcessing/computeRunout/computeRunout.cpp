// computeRunout: the run-out distance at every write time -> postProcessing/runout/.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "particles/ParticleCloud.hpp"
#include "postProcessing/RunoutHistory.hpp"

#include <iostream>

using namespace periSlide;

int main(int argc, char** argv)
{
    return runApplication("computeRunout", [&] {
        ArgumentParser args("computeRunout",
                            "Horizontal run-out distance of the sliding mass at every time directory with a displacement\n"
                            "field D: postProcessing/runout/runout.dat, a summary dictionary and runout.png. The\n"
                            "definition (toeAdvance or maxHorizontalDisplacement) is chosen in system/computeRunoutDict.");
        args.addDictOption("computeRunoutDict");
        args.addTimeOptions();
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const ParticleCloud cloud = readParticleCloud(c);
        Dictionary dict;
        if (std::filesystem::exists(args.dictPath())) {
            std::cout << "Reading " << args.dictPath().string() << "\n";
            dict = readDictionaryFile(args.dictPath());
        } else {
            std::cout << "No " << args.dictPath().string() << ": the default definition (toeAdvance) applies\n";
        }
        const RunoutDefinition definition = RunoutDefinition::read(dict, cloud.nDim, cloud.dx);
        dict.checkAllKeysUsed("computeRunout");
        std::cout << "Run-out: " << definition.describe() << "\n\n";

        const RunoutHistory history = computeRunoutHistory(c, cloud, definition, selectCaseTimes(c.root(), args.timeOptions(), &std::cout), std::cout);
        writeRunoutHistory(c, definition, history, std::cout);
        std::cout << "End\n";
        return 0;
    });
}
