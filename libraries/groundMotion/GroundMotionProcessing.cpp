#include "groundMotion/GroundMotionProcessing.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "groundMotion/ButterworthFilter.hpp"
#include "groundMotion/IntensityMeasures.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/TimeSeriesOperations.hpp"

namespace periSlide {

ProcessingSettings ProcessingSettings::read(const Dictionary& d, const std::function<double(const std::string&)>& fromControlDict)
{
    auto numberOrControlDict = [&](const std::string& key, const Range& range) {
        const Entry* e = d.findEntry(key);
        d.markUsed(key);
        if (!e) return 0.0;
        if (e->values.size() == 1 && e->values[0].kind == Value::Kind::Word && e->values[0].text == "controlDict") {
            if (!fromControlDict) throw InputError(e->where, key + " controlDict: no case controlDict to take it from");
            return fromControlDict(key);
        }
        return d.get<double>(key, range);
    };
    ProcessingSettings s;
    s.trim = d.getWordOrDefault("trim", "none", {"none", "D5-95", "D5-75"});
    s.trimMargin = d.getOrDefault<double>("trimMargin", 1.0, Range::nonNegative().meaning("(s)"));
    s.taper = d.getOrDefault<double>("taper", 0.0, Range::inRange(0, 0.5).meaning("(a fraction of the record at each end)"));
    s.baseline = parseBaselineMethod(d.getWordOrDefault("baseline", "none", {"none", "mean", "linear", "polynomial"}));
    s.baselineOrder = d.getOrDefault<int>("baselineOrder", 4, Range::inRange(3, 10));
    if (d.found("filter")) {
        const Dictionary& f = d.subDict("filter");
        FilterSettings fs;
        fs.type = f.getWord("type", {"bandPass", "highPass", "lowPass", "none"});
        if (fs.type != "none") {
            fs.order = f.getOrDefault<int>("order", 4, Range::inRange(1, 12));
            auto corner = [&](const std::string& key, double& value, SourceLocation& where) {
                value = f.get<double>(key, Range::positive().meaning("(Hz)"));
                where = f.entry(key).where;
            };
            if (fs.type == "lowPass") {
                corner("highCorner", fs.lowCorner, fs.lowCornerWhere);
            } else {
                corner("lowCorner", fs.lowCorner, fs.lowCornerWhere);
                if (fs.type == "bandPass") {
                    corner("highCorner", fs.highCorner, fs.highCornerWhere);
                    if (!(fs.lowCorner < fs.highCorner))
                        throw InputError(fs.highCornerWhere, "filter highCorner must be above lowCorner (" + formatNumber(fs.lowCorner) + " Hz)");
                }
            }
            s.filter = fs;
        }
    }
    s.deltaT = numberOrControlDict("deltaT", Range::nonNegative().meaning("(s; 0 keeps the record's step)"));
    if (s.deltaT < 0) throw InputError(d.entry("deltaT").where, "deltaT must be positive (or 0: keep the record's step)");
    s.scaleTo = d.getWordOrDefault("scaleTo", "none", {"none", "PGA", "PGV"});
    if (s.scaleTo == "PGA") {
        s.targetPGA = d.get<double>("targetPGA", Range::positive().meaning("(g)"));
    } else if (s.scaleTo == "PGV") {
        s.targetPGV = d.get<double>("targetPGV", Range::positive().meaning("(m/s)"));
    }
    s.endTime = numberOrControlDict("endTime", Range::nonNegative().meaning("(s; 0: no padding)"));
    if (s.endTime < 0) throw InputError(d.entry("endTime").where, "endTime (s) must be >= 0 (0: no padding)");
    return s;
}

Accelerogram processGroundMotion(Accelerogram a, const ProcessingSettings& s, std::vector<std::string>* log, double* endOfShaking)
{
    auto note = [&](const std::string& line) {
        if (log) log->push_back(line);
    };
    if (s.trim != "none") {
        const double t0 = husidTime(a, 0.05) - s.trimMargin;
        const double t1 = husidTime(a, s.trim == "D5-95" ? 0.95 : 0.75) + s.trimMargin;
        a = trimToWindow(a, std::max(0.0, t0), t1);
        note("trimmed to " + s.trim + " window [" + formatNumber(std::max(0.0, t0)) + ", " + formatNumber(t1) + "] s (margin " +
             formatNumber(s.trimMargin) + " s), time shifted to start at 0");
    }
    if (s.taper > 0) {
        applyCosineTaper(a.values, s.taper);
        note("cosine taper " + formatNumber(s.taper) + " at each end");
    }
    const std::string baselineName =
        toString(s.baseline) + (s.baseline == BaselineMethod::polynomial ? " (order " + std::to_string(s.baselineOrder) + ")" : "");
    if (s.baseline != BaselineMethod::none) {
        correctBaseline(a.values, a.dt, s.baseline, s.baselineOrder);
        note("baseline correction " + baselineName);
    }
    bool changedAfterBaseline = false;
    if (s.filter) {
        FilterSettings f = *s.filter;
        const double nyquist = 0.5 / a.dt;
        using T = ButterworthFilter::Type;
        const T type = f.type == "bandPass" ? T::bandPass : f.type == "highPass" ? T::highPass : T::lowPass;
        // The corner of a low-pass (lowCorner for lowPass, highCorner for bandPass) at or above
        // the record's Nyquist frequency: lowered to 0.8 of it (one dictionary serves records of
        // different steps, e.g. a suite); a high-pass corner there is an error.
        double& lowPassCorner = type == T::lowPass ? f.lowCorner : f.highCorner;
        const SourceLocation& lowPassWhere = type == T::lowPass ? f.lowCornerWhere : f.highCornerWhere;
        std::string lowered;
        if (type != T::highPass && lowPassCorner >= nyquist) {
            lowered = " (" + (lowPassWhere.file.empty() ? std::string() : lowPassWhere.str() + ": ") + "low-pass corner " +
                      formatNumber(lowPassCorner) + " Hz at or above the Nyquist frequency " + formatNumber(nyquist) + " Hz of dt " + formatNumber(a.dt) +
                      " s: lowered to " + formatNumber(0.8 * nyquist) + " Hz)";
            lowPassCorner = 0.8 * nyquist;
        }
        if (type != T::lowPass && f.lowCorner >= (type == T::bandPass ? lowPassCorner : nyquist))
            throw InputError(f.lowCornerWhere, "filter lowCorner " + formatNumber(f.lowCorner) + " Hz must lie below " +
                                                   (type == T::bandPass ? "the high corner " + formatNumber(lowPassCorner)
                                                                        : "the Nyquist frequency " + formatNumber(nyquist)) +
                                                   " Hz (record dt " + formatNumber(a.dt) + " s)");
        ButterworthFilter(type, a.dt, f.order, f.lowCorner, f.highCorner).apply(a.values);
        note("zero-phase Butterworth " + f.type + " order " + std::to_string(f.order) + ", corners " +
             (type == T::bandPass ? formatNumber(f.lowCorner) + "-" + formatNumber(f.highCorner) : formatNumber(f.lowCorner)) + " Hz" + lowered);
        changedAfterBaseline = true;
    }
    if (s.deltaT > 0 && std::abs(s.deltaT - a.dt) > 1e-12 * a.dt) {
        const double old = a.dt;
        a = resample(a, s.deltaT);
        note("resampled from dt " + formatNumber(old) + " s to " + formatNumber(s.deltaT) + " s" +
             (s.deltaT > old ? " (anti-alias low-pass first)" : " (linear interpolation)"));
        changedAfterBaseline = true;
    }
    const bool padded = s.endTime > a.duration();
    if (s.baseline != BaselineMethod::none && changedAfterBaseline) {
        correctBaseline(a.values, a.dt, s.baseline, s.baselineOrder, padded);
        note("baseline correction " + baselineName + " again after filtering/resampling" +
             (s.baseline == BaselineMethod::polynomial ? ": the solver's series ends at rest and in place" : ""));
    }
    if (s.scaleTo == "PGA") {
        const double pga = peakAbsolute(a.values);
        if (!(pga > 0)) throw Error("cannot scale to a target PGA: the motion is zero");
        scale(a, s.targetPGA * standardGravity / pga);
        note("scaled by " + formatNumber(s.targetPGA * standardGravity / pga) + " to PGA " + formatNumber(s.targetPGA) + " g");
    } else if (s.scaleTo == "PGV") {
        const double pgv = peakAbsolute(integrateTrapezoidal(a.values, a.dt));
        if (!(pgv > 0)) throw Error("cannot scale to a target PGV: the motion's velocity is zero");
        scale(a, s.targetPGV / pgv);
        note("scaled by " + formatNumber(s.targetPGV / pgv) + " to PGV " + formatNumber(s.targetPGV) + " m/s");
    }
    if (endOfShaking) *endOfShaking = a.duration();
    if (padded) {
        const double end = a.duration();
        padWithZeros(a, s.endTime);
        note("padded with zeros from " + formatNumber(end) + " s to " + formatNumber(a.duration()) + " s");
    }
    return a;
}

} // namespace periSlide
