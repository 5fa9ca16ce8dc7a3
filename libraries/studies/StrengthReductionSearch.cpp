#include "studies/StrengthReductionSearch.hpp"

#include "studies/MemberRun.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

namespace {
double toSignificantDigits(double x, int digits)
{
    std::ostringstream os;
    os << std::setprecision(digits) << x;
    return std::stod(os.str());
}

double positiveFinite(const Dictionary& d, const std::string& key, const std::string& what)
{
    return d.get<double>(key, Range::positive().meaning("(" + what + ")"));
}

/// The halvings that bring `range` to at most `tolerance`, counted the way the bisection does.
int halvings(double range, double tolerance, double slack)
{
    int n = 0;
    while (range > tolerance + slack) {
        range *= 0.5;
        ++n;
    }
    return n;
}

/// Upper - lower within rounding of the tolerance counts as reached (0.8 / 8 is not exactly 0.1).
double slackOf(const StrengthReductionSettings& s) { return 1e-12 * std::max(std::abs(s.lower), std::abs(s.upper)); }

} // namespace

const char* toString(StrengthReductionSettings::Keep keep)
{
    switch (keep) {
    case StrengthReductionSettings::Keep::all: return "all";
    case StrengthReductionSettings::Keep::latest: return "latest";
    case StrengthReductionSettings::Keep::summary: return "summary";
    }
    return "?";
}

StrengthReductionSettings StrengthReductionSettings::read(const Dictionary& d)
{
    StrengthReductionSettings s;
    const auto factors = d.get<std::vector<double>>("factors");
    s.factorsWhere = d.valueLocation("factors");
    if (factors.size() != 2)
        throw InputError(s.factorsWhere, "'factors' must be the bracket of the strength-reduction factor, (lower upper), got " +
                                             std::to_string(factors.size()) + " numbers");
    for (double f : factors)
        if (!(f > 0) || !std::isfinite(f))
            throw InputError(s.factorsWhere, "'factors': each strength-reduction factor must be a positive number, got " +
                                                 formatNumber(f));
    s.lower = factors[0];
    s.upper = factors[1];
    if (!(s.lower < s.upper))
        throw InputError(s.factorsWhere, "'factors' (" + formatNumber(s.lower) + " " + formatNumber(s.upper) +
                                             "): the lower strength-reduction factor (the slope stands) must come first and be "
                                             "less than the upper (it fails)");
    s.tolerance = positiveFinite(d, "tolerance", "the width of the final bracket of SRF");

    const Dictionary& c = d.subDict("criterion");
    s.criterionType = c.getWord("type", {"runout", "moving"});
    if (s.criterionType == "runout") {
        s.runoutLimit = positiveFinite(c, "limit", "m: a trial fails when its final run-out exceeds it");
    } else {
        s.movingRate = positiveFinite(c, "rate", "m/s: a trial fails when its run-out still grows faster at the end");
        s.movingWindow = positiveFinite(c, "window", "s: the time before the end over which the rate is taken");
    }

    const std::string keep = d.getWordOrDefault("keepTrials", "latest", {"all", "latest", "summary"});
    s.keepTrials = keep == "all" ? Keep::all : keep == "summary" ? Keep::summary : Keep::latest;
    return s;
}

std::string StrengthReductionSettings::verdictText(double runout, double rate) const
{
    if (criterionType == "moving")
        return "run-out " + formatNumber(runout) + " m, still growing at " + formatNumber(rate) + " m/s over the last " +
               formatNumber(movingWindow) + " s " + (rate > movingRate ? ">" : "<=") + " rate " + formatNumber(movingRate) + " m/s";
    return "run-out " + formatNumber(runout) + " m " + (runout > runoutLimit ? ">" : "<=") + " limit " + formatNumber(runoutLimit) + " m";
}

std::string StrengthReductionSettings::describeCriterion(const std::string& measuredBy, const std::string& when) const
{
    if (criterionType == "moving")
        return "failed when the run-out (" + measuredBy + ") still grows faster than " + formatNumber(movingRate) +
               " m/s over the last " + formatNumber(movingWindow) + " s of the run, " + when +
               " (the slope has not come to rest)";
    return "failed when the final run-out (" + measuredBy + ") exceeds " + formatNumber(runoutLimit) + " m " + when;
}

int StrengthReductionSettings::expectedTrials() const { return 2 + halvings(upper - lower, tolerance, slackOf(*this)); }

StrengthReductionResult bisectStrengthReduction(const StrengthReductionSettings& s, const SrfJudge& judge, std::ostream& log)
{
    StrengthReductionResult result;
    const int expected = s.expectedTrials();
    const double started = monotonicSeconds();
    auto judged = [&](double srf) {
        SrfTrial t = judge(srf);
        t.srf = srf;
        result.trials.push_back(t);
        std::ostringstream line;
        line << "Trial " << result.trials.size() << "/" << expected << "  SRF " << std::setw(10) << std::left << formatNumber(srf)
             << std::right << "  run-out " << std::setw(10) << std::setprecision(4) << t.runout << " m  "
             << (s.criterionType == "moving" ? "rate " + formatNumber(t.rate) + " m/s  " : std::string())
             << (t.failed ? "failed" : "stable") << "  ("
             << (t.reused ? "judged before, not run again" : formatDuration(t.seconds)) << "; "
             << formatDuration(monotonicSeconds() - started) << " in all)";
        log << line.str() << std::endl;
        return t.failed;
    };
    auto bracketText = [&] { return "(" + formatNumber(s.lower) + " " + formatNumber(s.upper) + ")"; };
    if (judged(s.lower))
        throw InputError(s.factorsWhere, "'factors' " + bracketText() + ": the slope fails at the lower strength-reduction factor " +
                                             formatNumber(s.lower) + " (" + s.verdictText(result.trials.back().runout, result.trials.back().rate) +
                                             "): lower it to a factor at which the slope stands");
    if (!judged(s.upper))
        throw InputError(s.factorsWhere, "'factors' " + bracketText() + ": the slope stands at the upper strength-reduction factor " +
                                             formatNumber(s.upper) + " (" + s.verdictText(result.trials.back().runout, result.trials.back().rate) +
                                             "): raise it to a factor at which the slope fails");
    result.lower = s.lower;
    result.upper = s.upper;
    const double slack = slackOf(s);
    while (result.upper - result.lower > s.tolerance + slack) {
        // The middle to 12 significant digits: a trial's name (SRF_<value>) and its record then read
        // 1.465, not the binary midpoint's 1.4649999999999999; far below any tolerance.
        const double mid = toSignificantDigits(0.5 * (result.lower + result.upper), 12);
        (judged(mid) ? result.upper : result.lower) = mid;
    }
    return result;
}

} // namespace periSlide
