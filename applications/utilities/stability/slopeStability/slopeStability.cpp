// slopeStability: limit-equilibrium check of a slope (Bishop's simplified method, grid search of
// slip circles) -> factor of safety and critical circle in postProcessing/slopeStability/, for the
// ground of blockParticlesDict and the soil of materialProperties and g (SlopeStabilityInputs.hpp:
// slopeStabilityDict overrides them only where it gives them); the
// yield acceleration of the critical circle (pseudo-static Bishop), the critical seismic circle,
// Newmark's sliding-block displacement under constant/groundMotion, and (-particles, after pdFoam)
// the displacement of the particles inside the circle beside it; (-slipBand, after pdFoam) how far
// the particle model's band of plastic strain lies from the critical circle.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/AtomicFile.hpp"
#include "core/Case.hpp"
#include "core/FoamFile.hpp"
#include "core/GnuplotFigure.hpp"
#include "core/TimeSeriesTable.hpp"
#include "limitEquilibrium/BishopSimplified.hpp"
#include "limitEquilibrium/NewmarkSlidingBlock.hpp"
#include "limitEquilibrium/SlopeStabilityInputs.hpp"
#include "particles/ParticleCloud.hpp"
#include "postProcessing/DisplacementField.hpp"
#include "postProcessing/SlidingMassDisplacement.hpp"
#include "postProcessing/SlipBand.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace periSlide;

namespace {

struct SeismicSettings {
    bool searchSeismicCircle = true;
    bool newmarkOnSeismicCircle = false;
    NewmarkSliding sliding = NewmarkSliding::downslope;
    double shakingStart = 0;
};

SeismicSettings readSeismic(const Dictionary& dict)
{
    SeismicSettings s;
    if (!dict.found("seismic")) return s;
    const Dictionary& d = dict.subDict("seismic");
    s.searchSeismicCircle = d.getOrDefault<bool>("searchSeismicCircle", true);
    s.newmarkOnSeismicCircle = d.getWordOrDefault("newmarkCircle", "static", {"static", "seismic"}) == "seismic";
    s.sliding = d.getWordOrDefault("sliding", "downslope", {"downslope", "symmetric"}) == "symmetric" ? NewmarkSliding::symmetric
                                                                                                    : NewmarkSliding::downslope;
    s.shakingStart = d.getOrDefault<double>("shakingStart", 0.0, Range::nonNegative().meaning("(s)"));
    if (s.newmarkOnSeismicCircle && !s.searchSeismicCircle)
        throw InputError(d.valueLocation("newmarkCircle"), "newmarkCircle seismic needs searchSeismicCircle true");
    return s;
}

void writeArc(const std::filesystem::path& file, const SlipCircle& c, const BishopResult& r, const std::string& title)
{
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# " << title << "\n" << std::setprecision(10);
        const int n = 200;
        for (int i = 0; i <= n; ++i) {
            const double x = r.entryX + (r.exitX - r.entryX) * i / n;
            const double dx = x - c.centre.x();
            os << x << ' ' << c.centre.y() - std::sqrt(std::max(0.0, c.radius * c.radius - dx * dx)) << '\n';
        }
    });
}

// The band of plastic strain of the latest time that has it, sector by sector along the critical
// circle, into slipBand.dat and the summary.
void writeSlipBand(const Case& c, const CriticalCircle& critical, const std::filesystem::path& dir, Dictionary& summary)
{
    const ParticleCloud cloud = readParticleCloud(c);
    const auto times = c.completeTimes(std::cout); // a time left incomplete by a killed run is skipped
    auto t = times.rbegin();
    while (t != times.rend() && !std::filesystem::exists(c.timePath(t->name) / "equivalentPlasticStrain")) ++t;
    if (t == times.rend()) throw Error("-slipBand: no time directory holds equivalentPlasticStrain (run pdFoam with the druckerPrager model first)");
    const auto file = c.timePath(t->name) / "equivalentPlasticStrain";
    const auto strain = readField<double>(file);
    if (strain.size() != cloud.size())
        throw IOError(file.string(), "holds " + std::to_string(strain.size()) + " values for " + std::to_string(cloud.size()) + " particles");
    const int nSectors = 20;
    const auto band = locateSlipBand(cloud.positions, strain, critical.circle.centre, critical.circle.radius, critical.result.entryX,
                                     critical.result.exitX, nSectors);
    writeFileAtomically(dir / "slipBand.dat", [&](std::ostream& os) {
        os << "# the band of equivalentPlasticStrain at t = " << t->name << " along the critical circle, " << nSectors
           << " sectors about its centre: angle [deg], band point x y [m] (where a band was found), deviation from the circle [m], "
              "width at half the sector's peak [m], largest strain in the sector [-]\n"
           << std::setprecision(8);
        for (const auto& s : band.sectors) {
            os << s.angle * 180 / std::acos(-1.0) << ' ';
            if (s.located)
                os << critical.circle.centre.x() + s.bandRadius * std::cos(s.angle) << ' '
                   << critical.circle.centre.y() + s.bandRadius * std::sin(s.angle) << ' ' << s.deviation << ' ' << s.width;
            else os << "nan nan nan nan";
            os << ' ' << s.peakStrain << '\n';
        }
    });
    std::cout << "\nSlip band (equivalentPlasticStrain at t = " << t->name << ") against the critical circle: found in " << band.located
              << " of " << nSectors << " sectors, mean distance " << band.meanAbsoluteDeviation << " m, largest "
              << band.maximumAbsoluteDeviation << " m; band width at half its peak " << band.meanWidth << " m\n";
    summary.setValue("slipBandTime", t->value);
    summary.setValue("slipBandSectors", static_cast<label>(band.located));
    summary.setValue("slipBandMeanDeviation", band.meanAbsoluteDeviation);
    summary.setValue("slipBandMaximumDeviation", band.maximumAbsoluteDeviation);
    summary.setValue("slipBandWidth", band.meanWidth);
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("slopeStability", [&] {
        ArgumentParser args("slopeStability",
                            "Factor of safety of a 2D slope by Bishop's simplified method of slices, with a grid search\n"
                            "of slip circles; writes the critical circle to postProcessing/slopeStability/ (for the\n"
                            "pictures of the gravity-slope validation).");
        args.addDictOption("slopeStabilityDict");
        args.addBoolOption("particles", "after pdFoam: the displacement of the particles inside the Newmark circle at every time with D");
        args.addBoolOption("slipBand", "after pdFoam: the band of equivalentPlasticStrain of the latest time against the critical circle");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        std::cout << "Reading " << args.dictPath().string() << "\n";
        const Dictionary dict = readDictionaryFile(args.dictPath());
        // Ground, soil and g from the case (blockParticlesDict, materialProperties, g) unless
        // slopeStabilityDict overrides them; the log says which.
        const SlopeStabilityInputs inputs = readSlopeStabilityInputs(dict, c.root(), std::cout);
        const std::optional<GroundProfile> ground = inputs.ground;
        const SoilStrength& soil = inputs.soil;
        const CircleSearch& search = inputs.search;
        const SeismicSettings seismic = readSeismic(dict);
        dict.checkAllKeysUsed("slopeStability");

        std::cout << "Searching " << search.nx << " x " << search.ny << " centres x " << search.nRadii << " radii, then refining\n";
        const auto critical = findCriticalCircle(*ground, soil, search);
        if (!critical)
            throw InputError(dict.found("search") ? dict.subDict("search").where() : dict.where(),
                             "no trial circle cuts a sliding mass out of the slope; move the centre box (search { centreMin; "
                             "centreMax; }) above the slope face");

        const auto& r = critical->result;
        std::cout << std::setprecision(4) << "\nCritical circle: centre (" << critical->circle.centre.x() << ' '
                  << critical->circle.centre.y() << "), radius " << critical->circle.radius << ", from x = " << r.entryX
                  << " to x = " << r.exitX << "\nFactor of safety (Bishop simplified): " << r.factorOfSafety << "  ("
                  << critical->circlesTried << " circles tried"
                  << (r.minimumM < 0.2 ? "; warning: m_alpha < 0.2 on some slices, the result is unreliable" : "") << ")\n";
        if (r.factorOfSafety < 1.0) std::cout << "The slope is not stable under gravity alone by this analysis (F < 1).\n";

        const auto dir = c.postProcessing("slopeStability");
        Dictionary summary("slopeStabilitySummary");
        summary.set("method", Value::string("Bishop simplified, circular slip surfaces"));
        summary.setValue("factorOfSafety", r.factorOfSafety);
        summary.setValue("centre", critical->circle.centre);
        summary.setValue("radius", critical->circle.radius);
        summary.setValue("entryX", r.entryX);
        summary.setValue("exitX", r.exitX);
        summary.setValue("slidingArea", r.slidingArea);
        summary.setValue("circlesTried", static_cast<label>(critical->circlesTried));
        FoamFileHeader h;
        h.location = "postProcessing/slopeStability";

        // Pseudo-static: the yield coefficient of the static critical circle, and the circle of least k_y.
        // Where the method fails (no k gives F = 1 with a positive driving moment and m_alpha > 0)
        // there is no yield acceleration and no Newmark displacement; the static results stand.
        const auto ky = yieldCoefficient(*ground, critical->circle, soil, search.nSlices);
        if (ky) {
            std::cout << "Yield acceleration of the critical circle (pseudo-static Bishop, F = 1): k_y = " << ky->coefficient << " g\n";
            summary.setValue("yieldAcceleration", ky->coefficient);
        } else {
            std::cout << "No yield acceleration: no seismic coefficient gives the critical circle F = 1 by pseudo-static Bishop\n";
        }
        std::optional<CriticalCircle> seismicCircle;
        if (seismic.searchSeismicCircle) {
            CircleSearch s = search;
            s.objective = CircleObjective::yieldCoefficient;
            seismicCircle = findCriticalCircle(*ground, soil, s);
        }
        if (seismicCircle) {
            std::cout << "Critical seismic circle (least k_y): centre (" << seismicCircle->circle.centre.x() << ' '
                      << seismicCircle->circle.centre.y() << "), radius " << seismicCircle->circle.radius << ", from x = "
                      << seismicCircle->result.entryX << " to x = " << seismicCircle->result.exitX << ": k_y = "
                      << seismicCircle->yieldCoefficient << " g, static F = " << seismicCircle->result.factorOfSafety << "  ("
                      << seismicCircle->circlesTried << " circles tried)\n";
            summary.setValue("seismicYieldAcceleration", seismicCircle->yieldCoefficient);
            summary.setValue("seismicCentre", seismicCircle->circle.centre);
            summary.setValue("seismicRadius", seismicCircle->circle.radius);
            summary.setValue("seismicFactorOfSafety", seismicCircle->result.factorOfSafety);
        }
        if (seismic.searchSeismicCircle && !seismicCircle) std::cout << "No critical seismic circle: no circle has a yield acceleration\n";
        const bool onSeismic = seismic.newmarkOnSeismicCircle;
        const CriticalCircle& newmarkCircle = onSeismic && seismicCircle ? *seismicCircle : *critical;
        std::optional<double> newmarkKy;
        if (onSeismic && seismicCircle) newmarkKy = seismicCircle->yieldCoefficient;
        if (!onSeismic && ky) newmarkKy = ky->coefficient;

        // Newmark's sliding block under the case's ground motion, along the slip surface.
        std::optional<NewmarkResult> newmark;
        const auto motionFile = c.constant() / "groundMotion";
        if (std::filesystem::exists(motionFile)) {
            const TimeSeriesTable motion = TimeSeriesTable::read(motionFile);
            std::cout << "\nRead " << motionFile.string() << ": " << motion.times().size() << " samples to t = " << motion.endTime()
                      << " s along (" << motion.direction.transpose() << ")\n";
            if (!newmarkKy) {
                std::cout << "No Newmark displacement: the circle has no yield acceleration\n";
            } else if (!(*newmarkKy > 0)) {
                std::cout << "No Newmark displacement: k_y <= 0, the mass slides under gravity alone\n";
            } else {
                const auto a = downhillDrivingAcceleration(motion, ground->downhillDirection());
                const double g = soil.unitWeight / inputs.density;
                newmark = newmarkSlidingBlock(motion.times(), a, *newmarkKy * g, seismic.sliding);
                double peak = 0;
                for (double v : a) peak = std::max(peak, std::abs(v));
                std::cout << "Newmark (1965) rigid block on the " << (seismic.newmarkOnSeismicCircle ? "seismic" : "static")
                          << " critical circle, k_y = " << *newmarkKy << " g, "
                          << (seismic.sliding == NewmarkSliding::downslope ? "sliding downslope only" : "sliding both ways")
                          << ": PGA " << peak / g << " g, " << newmark->episodes << " sliding episodes, " << newmark->slidingTime
                          << " s sliding, peak relative velocity " << newmark->peakVelocity << " m/s\n"
                          << "Newmark displacement (along the slip surface): " << newmark->displacement << " m\n";
                summary.set("newmarkCircle", Value::word(seismic.newmarkOnSeismicCircle ? "seismic" : "static"));
                summary.set("newmarkSliding", Value::word(seismic.sliding == NewmarkSliding::downslope ? "downslope" : "symmetric"));
                summary.setValue("newmarkYieldAcceleration", *newmarkKy);
                summary.setValue("newmarkDisplacement", newmark->displacement);
                summary.setValue("newmarkPeakVelocity", newmark->peakVelocity);
                summary.setValue("newmarkSlidingTime", newmark->slidingTime);
                summary.setValue("groundMotionPGA", peak / g);
                writeFileAtomically(dir / "newmarkDisplacement.dat", [&](std::ostream& os) {
                    os << "# Newmark sliding block, k_y = " << *newmarkKy << " g: t [s] (of constant/groundMotion), a downhill [m/s^2], "
                                                                           "relative velocity [m/s], displacement along the slip surface [m]\n"
                       << std::setprecision(10);
                    for (const auto& p : newmark->history)
                        os << p.time << ' ' << p.acceleration << ' ' << p.velocity << ' ' << p.displacement << '\n';
                });
            }
        }

        // The particle model's sliding mass: the particles inside the circle Newmark's block stands for.
        std::filesystem::path particleFile;
        if (args.found("particles")) {
            const ParticleCloud cloud = readParticleCloud(c);
            const auto mass = particlesInsideCircle(cloud.positions, newmarkCircle.circle.centre, newmarkCircle.circle.radius);
            particleFile = dir / "particleDisplacement.dat";
            std::optional<SlidingMassDisplacement> last;
            double lastTime = 0;
            std::ostringstream rows;
            rows << std::setprecision(10);
            for (const auto& t : c.completeTimes(std::cout)) {
                // Before the shaking D is the gravity stage's (pdFoam resets it when the shaking starts).
                if (t.value < seismic.shakingStart) continue;
                const auto D = readDisplacementField(c, t.name, cloud.size());
                if (!D) continue;
                last = slidingMassDisplacement(cloud.positions, *D, mass, newmarkCircle.circle.centre, newmarkCircle.circle.radius,
                                               ground->downhillDirection());
                lastTime = t.value;
                rows << t.value << ' ' << t.value - seismic.shakingStart << ' ' << last->alongSlip << ' ' << last->horizontal << '\n';
            }
            if (!last) throw Error("-particles: the case has no time directory with D from t = shakingStart on (run pdFoam first)");
            writeFileAtomically(particleFile, [&](std::ostream& os) {
                os << "# the " << mass.size() << " particles inside the circle: t [s], t - shakingStart [s], displacement along the "
                                                "circle (R x their rotation about its centre) [m], mean horizontal displacement [m]; downhill > 0\n"
                   << rows.str();
            });
            std::cout << "\nParticles inside the circle: " << mass.size() << "; at t = " << lastTime << " s their displacement along the circle "
                      << last->alongSlip << " m, mean horizontal " << last->horizontal << " m\n";
            summary.setValue("particleDisplacement", last->alongSlip);
            summary.setValue("particleHorizontalDisplacement", last->horizontal);
            summary.setValue("particleTime", lastTime);
            summary.setValue("slidingMassParticles", static_cast<label>(mass.size()));
        }
        if (args.found("slipBand")) writeSlipBand(c, *critical, dir, summary);
        writeDictionaryFile(dir / "slopeStabilitySummary", summary, h);

        const auto arcFile = dir / "criticalCircle.dat";
        std::ostringstream arcTitle;
        arcTitle << "critical slip circle (x y), F = " << r.factorOfSafety;
        writeArc(arcFile, critical->circle, r, arcTitle.str());
        const auto seismicArcFile = dir / "seismicCircle.dat";
        if (seismicCircle) {
            std::ostringstream t;
            t << "critical seismic circle (x y), k_y = " << seismicCircle->yieldCoefficient << " g";
            writeArc(seismicArcFile, seismicCircle->circle, seismicCircle->result, t.str());
        }
        const auto surfaceFile = dir / "surface.dat";
        writeFileAtomically(surfaceFile, [&](std::ostream& os) {
            os << "# ground surface (x y)\n";
            for (const auto& p : ground->surface()) os << p.x() << ' ' << p.y() << '\n';
        });
        std::ostringstream plot;
        plot << std::setprecision(4) << "set title 'Critical circle, Bishop simplified: F = " << r.factorOfSafety << "'\n"
             << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset grid\n"
             << "set yrange [" << ground->baseLevel() << ":*]\n"
             << "set object 1 circle at " << critical->circle.centre.x() << "," << critical->circle.centre.y()
             << " size 0.3 fc rgb 'red' fs solid\n"
             << "plot " << gnuplotQuoted(surfaceFile) << " with lines lw 2 lc rgb 'black' title 'ground surface', "
             << gnuplotQuoted(arcFile) << " with lines lw 2 lc rgb 'red' title 'critical circle'";
        // The seismic circle only where the dictionary asks for the seismic analysis: the figure of
        // a case without it stays as it was.
        if (seismicCircle && dict.found("seismic"))
            plot << ", " << gnuplotQuoted(seismicArcFile) << " with lines lw 2 dt 2 lc rgb 'blue' title 'critical seismic circle'";
        plot << "\n";
        std::string why;
        const bool plotted = renderGnuplotPng(dir / "slopeStability.png", plot.str(), why);
        std::cout << "\nWrote " << (dir / "slopeStabilitySummary").string() << "\nWrote " << arcFile.string() << "\n";
        if (plotted) std::cout << "Wrote " << (dir / "slopeStability.png").string() << "\n";
        else std::cout << "No figure: " << why << "\n";
        if (newmark) {
            std::ostringstream nplot;
            nplot << std::setprecision(3) << "set title 'Newmark sliding block, k_y = " << *newmarkKy << " g: " << newmark->displacement
                  << " m'\nset xlabel 't [s] (from the start of the ground motion)'\nset ylabel 'displacement downhill [m]'\n"
                  << "set grid\nset key right bottom\n"
                  << "plot " << gnuplotQuoted(dir / "newmarkDisplacement.dat") << " using 1:4 with lines lw 2 lc rgb 'red' title "
                  << "'Newmark, along the slip surface'";
            if (!particleFile.empty())
                nplot << ", " << gnuplotQuoted(particleFile) << " using 2:3 with linespoints lw 2 lc rgb 'blue' title "
                      << "'particles inside the circle, along it', " << gnuplotQuoted(particleFile)
                      << " using 2:4 with linespoints lw 1 dt 2 lc rgb 'blue' title 'particles inside the circle, mean horizontal'";
            nplot << "\n";
            std::string whyNot;
            if (renderGnuplotPng(dir / "newmarkDisplacement.png", nplot.str(), whyNot))
                std::cout << "Wrote " << (dir / "newmarkDisplacement.png").string() << "\n";
            else std::cout << "No Newmark figure: " << whyNot << "\n";
        }
        std::cout << "End\n";
        return 0;
    });
}
