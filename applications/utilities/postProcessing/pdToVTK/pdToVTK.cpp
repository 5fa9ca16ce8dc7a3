// pdToVTK: the reference configuration and the time directories -> VTK/ (.vtu per time + .pvd).

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "particles/ParticleCloud.hpp"
#include "postProcessing/ParticleFieldsToVtk.hpp"

#include <iostream>

using namespace periSlide;

int main(int argc, char** argv)
{
    return runApplication("pdToVTK", [&] {
        ArgumentParser args("pdToVTK",
                            "Write the particles of the case as VTK XML files for ParaView: VTK/<case>_reference.vtu,\n"
                            "one VTK/<case>_<time>.vtu per time directory with every particle field as point data,\n"
                            "and VTK/<case>.pvd, the time series to open in ParaView.");
        args.addTimeOptions();
        args.addBoolOption("reference", "place the points at their reference positions, not reference + D");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const ParticleCloud cloud = readParticleCloud(c);
        std::cout << "Read " << cloud.size() << " particles from " << c.particlesPath().string() << "\n";

        VtkExportOptions options;
        options.referencePositions = args.found("reference");
        options.times = selectCaseTimes(c.root(), args.timeOptions(), &std::cout);
        exportCaseToVtk(c, cloud, options, std::cout);
        std::cout << "End\n";
        return 0;
    });
}
