// surfaceProfile: the free-surface profile of the particles at chosen times (the sand-column
// collapse of section 2.5: profiles at 40, 80 and 320 ms), its front (run-out) and largest height
// -> postProcessing/surfaceProfile/{<time>.dat, surfaceProfileSummary, surfaceProfile.png}.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"
#include "core/GnuplotFigure.hpp"
#include "core/MemoryEstimate.hpp"
#include "particles/ParticleCloud.hpp"
#include "postProcessing/DisplacementField.hpp"
#include "postProcessing/SurfaceProfile.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace periSlide;

namespace {
void writeProfile(const std::filesystem::path& file, const std::string& time, const SurfaceProfile& p)
{
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# Free-surface profile at t = " << time << " s, written by surfaceProfile\n"
           << "# position along the run-out direction [m]    height above the ground [m]    particles in the bin\n"
           << std::setprecision(10);
        for (std::size_t i = 0; i < p.height.size(); ++i) {
            if (p.count[i] == 0) os << "\n"; // a gap in the plotted line
            else os << p.binCentre[i] << ' ' << p.height[i] << ' ' << p.count[i] << '\n';
        }
    });
}
} // namespace

int main(int argc, char** argv)
{
    return runApplication("surfaceProfile", [&] {
        ArgumentParser args("surfaceProfile",
                            "Free-surface profile (height of the highest particle per bin along the run-out direction) at\n"
                            "each selected time, with the front and the largest height, against the initial profile.");
        args.addDictOption("surfaceProfileDict");
        args.addTimeOptions();
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const ParticleCloud cloud = readParticleCloud(c);
        Dictionary dict;
        if (std::filesystem::exists(args.dictPath())) dict = readDictionaryFile(args.dictPath());
        SurfaceProfileSettings s;
        s.binWidth = dict.getOrDefault<double>("binWidth", 2 * cloud.dx, Range::positive().meaning("(m)"));
        s.minimumCount = dict.getOrDefault<int>("minimumCount", 3, Range::atLeast(1).meaning("(particles)"));
        s.groundLevel = dict.getOrDefault<double>("groundLevel", 0.0);
        if (dict.found("binWidth")) {
            const double bins = surfaceProfileBins(cloud.positions, s);
            requireMemory(bins * surfaceProfileBytesPerBin, formatNumber(bins) + " bins of the initial profile", dict.valueLocation("binWidth"),
                          "a larger binWidth");
        }
        s.halfSpacing = 0.5 * cloud.dx;
        s.up = cloud.nDim == 3 ? Vector3::UnitZ() : Vector3::UnitY();
        dict.checkAllKeysUsed("surfaceProfile");
        std::cout << "Bins of " << s.binWidth << " m along x, heights above " << s.groundLevel
                  << " m; the front is the far edge of the last bin with at least " << s.minimumCount << " particles\n\n";

        const auto times = selectCaseTimes(c.root(), args.timeOptions(), &std::cout); // (before anything is written)
        const SurfaceProfile initial = surfaceProfile(cloud.positions, s);
        // Every profile before the first is written: a field that cannot be read leaves the
        // earlier outputs as they were.
        std::vector<std::pair<TimeDirectory, SurfaceProfile>> profiles;
        for (const auto& t : times) {
            const auto D = readDisplacementField(c, t.name, cloud.size());
            if (!D) continue;
            std::vector<Vector3> x(cloud.size());
            for (std::size_t i = 0; i < x.size(); ++i) x[i] = cloud.positions[i] + (*D)[i];
            profiles.emplace_back(t, surfaceProfile(x, s));
        }
        const auto dir = c.postProcessing("surfaceProfile");
        writeProfile(dir / "initial.dat", "0 (reference)", initial);
        std::cout << "Initial: front " << initial.front << " m, height " << initial.largestHeight << " m\n";
        Dictionary summary("surfaceProfileSummary");
        summary.setValue("initialFront", initial.front);
        summary.setValue("initialHeight", initial.largestHeight);
        std::string plot = "plot " + gnuplotQuoted(dir / "initial.dat") + " using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'initial'";
        double finalFront = initial.front, finalHeight = initial.largestHeight, finalTime = 0;
        for (const auto& [t, p] : profiles) {
            writeProfile(dir / (t.name + ".dat"), t.name, p);
            std::cout << "Time " << std::setw(10) << t.name << "  front " << p.front << " m (run-out " << p.front - initial.front
                      << " m)  height " << p.largestHeight << " m\n";
            plot += ", \\\n     " + gnuplotQuoted(dir / (t.name + ".dat")) + " using 1:2 with lines lw 2 title 't = " + t.name + " s'";
            finalFront = p.front;
            finalHeight = p.largestHeight;
            finalTime = t.value;
        }
        summary.setValue("finalTime", finalTime);
        summary.setValue("finalFront", finalFront);
        summary.setValue("finalRunout", finalFront - initial.front);
        summary.setValue("finalHeight", finalHeight);
        FoamFileHeader h;
        h.location = "postProcessing/surfaceProfile";
        writeDictionaryFile(dir / "surfaceProfileSummary", summary, h);
        std::cout << "\nFinal (t = " << finalTime << " s): front " << finalFront << " m, run-out " << finalFront - initial.front
                  << " m, height " << finalHeight << " m\nWrote " << (dir / "surfaceProfileSummary").string() << "\n";
        std::string why;
        const auto png = dir / "surfaceProfile.png";
        if (renderGnuplotPng(png, "set title 'Free-surface profile'\nset xlabel 'x [m]'\nset ylabel 'height [m]'\nset grid\n"
                                  "set size ratio -1\nset key top right\n" + plot + "\n", why))
            std::cout << "Wrote " << png.string() << "\n";
        else
            std::cout << "No figure: " << why << "\n";
        std::cout << "End\n";
        return 0;
    });
}
