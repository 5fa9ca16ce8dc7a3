// plotParticles: PNG pictures of the (deformed) particles coloured by a field, at chosen times,
// like the method paper's Figs 6 and 8 (horizontal displacement, plastic strain).

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "particles/ParticleCloud.hpp"
#include "postProcessing/ParticlePicture.hpp"

#include <iostream>

using namespace periSlide;

int main(int argc, char** argv)
{
    return runApplication("plotParticles", [&] {
        ArgumentParser args("plotParticles",
                            "Draw the particles at their current positions (reference + D), coloured by a field, as PNG\n"
                            "pictures postProcessing/plotParticles/<field>_<time>.png (gnuplot); several times share one\n"
                            "frame and colour range.");
        args.addTimeOptions();
        args.addOption("field", "NAME", "the field to colour by (default: D)");
        args.addOption("component", "C", "x, y, z or magnitude for vectors; xx, xy, yy, ... for tensors (default: x)");
        args.addOption("overlay", "FILE", "a file of (x y) lines to draw on top, e.g. the critical circle of slopeStability");
        args.addOption("range", "MIN:MAX", "fix the colour range (default: the field's range over the times drawn)");
        args.addBoolOption("reference", "draw the particles at their reference positions");
        args.addOption("view", "side|top", "3D: the plane drawn, side (x-y, default) or top (x-z seen from +y: the surface)");
        args.addOption("slice", "AXIS:VALUE", "3D: only the layer of particles within dx/2 of AXIS = VALUE (reference), e.g. z:10");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const ParticleCloud cloud = readParticleCloud(c);
        PictureOptions options;
        options.field = args.optionOrDefault("field", "D");
        options.component = args.optionOrDefault("component", "x");
        options.referencePositions = args.found("reference");
        if (args.found("overlay")) {
            options.overlay = args.option("overlay");
            std::cout << "Overlay " << options.overlay.string() << ": " << checkOverlayFile(options.overlay) << " points\n";
        }
        if (args.found("range")) options.range = parseColourRange(args.option("range"));
        options.view = args.optionOrDefault("view", "side");
        if (options.view != "side" && options.view != "top") throw Error("-view " + options.view + ": the views are side and top");
        if (args.found("slice")) {
            options.slice = parseSlice(args.option("slice"));
            std::cout << "Slice " << args.option("slice") << ": " << slicedParticles(cloud, options).size() << " of " << cloud.size()
                      << " particles\n";
        }

        auto times = selectCaseTimes(c.root(), args.timeOptions(), &std::cout);
        if (times.empty()) throw Error("plotParticles: no time directory selected in " + c.root().string());
        // Several times: one region and one colour range for all, so that the pictures compare.
        if (times.size() > 1) {
            options = commonPictureFrame(c, cloud, times, options);
            std::cout << "One frame and colour range [" << options.range->first << ", " << options.range->second
                      << "] for the " << times.size() << " times\n";
        }
        for (const auto& t : times) drawParticlePicture(c, cloud, t, options, std::cout);
        std::cout << "End\n";
        return 0;
    });
}
