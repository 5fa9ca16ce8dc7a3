#include "postProcessing/RunoutHistory.hpp"

#include "core/AtomicFile.hpp"
#include "core/GnuplotFigure.hpp"
#include "postProcessing/DisplacementField.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace periSlide {

RunoutHistory computeRunoutHistory(const Case& c, const ParticleCloud& cloud, const RunoutDefinition& definition,
                                   const std::vector<TimeDirectory>& times, std::ostream& log)
{
    RunoutHistory history;
    RunoutDefinition maxDefinition = definition;
    maxDefinition.method = RunoutDefinition::Method::maxHorizontalDisplacement;
    maxDefinition.percentile = 100;
    for (const auto& t : times) {
        const auto read = readDisplacementField(c, t.name, cloud.size());
        if (!read) {
            log << "Time " << t.name << ": no D, skipped\n";
            continue;
        }
        const auto& D = *read;
        RunoutSample s{t.value, runoutDistance(cloud.positions, D, definition), runoutDistance(cloud.positions, D, maxDefinition)};
        log << "Time " << std::setw(10) << t.name << "  run-out " << std::setw(12) << s.runout << " m   max horizontal D "
            << s.maxHorizontalDisplacement << " m\n";
        history.samples.push_back(s);
    }
    if (history.samples.empty())
        throw Error("computeRunout: no time directory with a displacement field D in " + c.root().string() +
                    " (run the solver first, or check -time)");
    return history;
}

void writeRunoutHistory(const Case& c, const RunoutDefinition& definition, const RunoutHistory& history, std::ostream& log)
{
    const auto dir = c.postProcessing("runout");
    const auto dat = dir / "runout.dat";
    // The ground motion's record time 0, when the case shook: record time = time - shakingStartTime.
    const auto shakingStart = caseShakingStartTime(c.root());
    // The fields are finite where they are read (core/Field); a non-finite run-out would still be
    // a wrong number in a table that studies collect, so it stops here, before anything is written.
    for (const auto& s : history.samples)
        if (!std::isfinite(s.runout) || !std::isfinite(s.maxHorizontalDisplacement))
            throw Error("computeRunout: the run-out at t = " + formatNumber(s.time) + " s is " + formatNumber(s.runout) +
                        " m (max horizontal displacement " + formatNumber(s.maxHorizontalDisplacement) + " m): not a number to tabulate");
    writeFileAtomically(dat, [&](std::ostream& os) {
        os << "# Run-out distance against time, written by computeRunout\n"
           << "# definition: " << definition.describe() << "\n";
        if (shakingStart)
            os << std::setprecision(10) << "# shakingStartTime " << *shakingStart
               << " s: the ground motion's record time 0 (record time = time - shakingStartTime)\n";
        os << "# time [s]    runout [m]    maxHorizontalDisplacement [m]\n"
           << std::setprecision(10);
        for (const auto& s : history.samples) os << s.time << ' ' << s.runout << ' ' << s.maxHorizontalDisplacement << '\n';
    });

    const RunoutSample& last = history.samples.back();
    const auto peak = std::max_element(history.samples.begin(), history.samples.end(),
                                       [](const RunoutSample& a, const RunoutSample& b) { return a.runout < b.runout; });
    Dictionary summary("runoutSummary");
    summary.setValue("method", definition.methodName());
    summary.set("definition", Value::string(definition.describe()));
    summary.setValue("percentile", definition.percentile);
    summary.setValue("direction", definition.direction);
    summary.setValue("finalTime", last.time);
    summary.setValue("finalRunout", last.runout);
    summary.setValue("finalMaxHorizontalDisplacement", last.maxHorizontalDisplacement);
    summary.setValue("peakRunout", peak->runout);
    summary.setValue("peakTime", peak->time);
    if (shakingStart) summary.setValue("shakingStartTime", *shakingStart);
    FoamFileHeader h;
    h.location = "postProcessing/runout";
    writeDictionaryFile(dir / "runoutSummary", summary, h);

    std::string why;
    const auto png = dir / "runout.png";
    const std::string commands = "set title 'Run-out distance (" + definition.methodName() + ")'\n"
                                 "set xlabel 'time [s]'\nset ylabel 'run-out [m]'\nset grid\nset key top left\n"
                                 "plot " + gnuplotQuoted(dat) + " using 1:2 with linespoints lw 2 pt 7 ps 0.6 title 'run-out', \\\n"
                                 "     '' using 1:3 with lines lw 1 dt 2 title 'max horizontal displacement'\n";
    const bool plotted = renderGnuplotPng(png, commands, why);
    log << "\nFinal run-out " << last.runout << " m at t = " << last.time << " s (peak " << peak->runout << " m at t = "
        << peak->time << " s)\n"
        << "Wrote " << dat.string() << "\n"
        << "Wrote " << (dir / "runoutSummary").string() << "\n";
    if (plotted) log << "Wrote " << png.string() << "\n";
    else log << "No figure: " << why << "\n";
}

} // namespace periSlide
