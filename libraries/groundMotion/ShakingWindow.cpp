#include "groundMotion/ShakingWindow.hpp"

#include "groundMotion/GroundMotionRecord.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

std::optional<ShakingWindow> shakingWindow(const Dictionary& control)
{
    if (!control.found("endTime")) return std::nullopt;
    ShakingWindow w;
    const double endTime = control.get<double>("endTime");
    w.end = endTime;
    w.endReason = "endTime " + formatNumber(endTime) + " of system/controlDict";
    if (!control.found("stages")) {
        w.stage = "dynamic";
        return w;
    }
    const Dictionary& stages = control.subDict("stages");
    double t = 0;
    for (const auto& name : stages.subDictKeys()) {
        const Dictionary& s = stages.subDict(name);
        const bool geostatic = s.getOrDefault<std::string>("type", "dynamic") == "geostatic";
        const double duration = s.getOrDefault<double>("duration", -1.0);
        if (!geostatic && s.getOrDefault<bool>("groundMotion", false)) {
            w.stage = name;
            w.start = t;
            if (duration > 0 && t + duration < endTime) {
                w.end = t + duration;
                w.endReason = "the end of stage '" + name + "' (duration " + formatNumber(duration) + " s)";
            }
            return w;
        }
        if (duration > 0) {
            t += duration;
            if (geostatic) w.mayStartSooner = true;
        } else {
            w.mayStartLater = true;
        }
    }
    return std::nullopt;
}

std::string motionCutWarning(const ShakingWindow& w, const TimeSeriesTable& table, double endOfShaking)
{
    const auto& t = table.times();
    const auto& a = table.values();
    if (t.size() < 2) return {};
    const double dt = t[1] - t[0];
    const double applied = w.end - w.start; // of the motion's own time
    const double cut = endOfShaking - applied;
    if (!(cut > 0.5 * dt)) return {};
    double peak = 0, peakCut = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        peak = std::max(peak, std::abs(a[i]));
        if (t[i] > applied && t[i] <= endOfShaking) peakCut = std::max(peakCut, std::abs(a[i]));
    }
    std::ostringstream os;
    os << std::setprecision(4) << "--> WARNING: the run cuts the motion: it shakes for " << endOfShaking
       << " s (to the end of the shaking, before any zero padding) from the start of stage '" << w.stage << "' at t = " << w.start << " s"
       << (w.mayStartSooner || w.mayStartLater ? " (the stages before it at their full durations)" : "") << ", and the run stops applying it at t = "
       << w.end << " s (" << w.endReason << "): its last " << cut << " s (t = " << applied << " to " << endOfShaking
       << " s of the motion) are never applied; peak |a| there " << peakCut / standardGravity << " g, "
       << (peak > 0 ? 100 * peakCut / peak : 0.0) << " % of the motion's peak.";
    const bool byEndTime = w.endReason.rfind("endTime", 0) == 0; // a stage's own end moves with its start
    if (w.mayStartSooner && byEndTime) {
        os << " A geostatic stage before it may end sooner, at its kinetic-energy tolerance: then less is cut, ";
        if (w.end - endOfShaking > 0) os << "nothing if the shaking starts before t = " << w.end - endOfShaking << " s.";
        else os << "but " << endOfShaking - w.end << " s even if it started at t = 0.";
    }
    if (w.mayStartLater && byEndTime) os << " A stage before it has no duration: the shaking starts later and more is cut.";
    os << " Lengthen endTime (or the stage), or shorten the motion.";
    return os.str();
}

} // namespace periSlide
