// Factor `cohesionField`: realisations of the base case's random cohesion field
// (system/setCohesionFieldDict), or the uniform field.
//
//     field
//     {
//         type    cohesionField;
//         first   0;            // realisations first ... first + count - 1 (the dictionary's seed)
//         count   20;
//         set     { CoV 0.5; }  // optional: entries of setCohesionFieldDict changed for every level
//         // uniform true;      // instead: one level, the uniform field (mode uniform)
//         // choose { study "../monteCarloCohesion"; count 4; }   // instead of first: the count
//         //        realisations whose final run-out in that (collected) study lies nearest its mean
//     }

#include "studies/StudyCollection.hpp"
#include "studies/StudyFactor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace periSlide {

namespace {

const char* const fieldDict = "system/setCohesionFieldDict";

/// The realisations of `factor` in the collected study at `study` whose final run-out lies nearest
/// the mean of all its members, nearest first.
std::vector<long> realisationsNearestTheMean(const std::filesystem::path& study, const std::string& factor, int count,
                                             const SourceLocation& where)
{
    const StudyResults results = readStudyResults(study);
    std::vector<std::pair<double, long>> byRunout; // (run-out, realisation)
    for (const auto& m : results.members) {
        const auto f = m.factors.find(factor);
        const auto r = m.scalars.find("finalRunout");
        if (f == m.factors.end() || r == m.scalars.end()) continue;
        try {
            byRunout.emplace_back(r->second, std::stol(f->second));
        } catch (const std::exception&) {
            throw InputError(where, "choose: member " + m.name + " of " + study.string() + " has the value '" + f->second +
                                        "' of factor " + factor + ", not a realisation number");
        }
    }
    if (byRunout.empty())
        throw InputError(where, "choose: the study " + study.string() + " has no finished member with a factor " + factor +
                                    " (run and collect it first)");
    double mean = 0;
    for (const auto& [runout, i] : byRunout) mean += runout;
    mean /= static_cast<double>(byRunout.size());
    std::stable_sort(byRunout.begin(), byRunout.end(),
                     [&](const auto& a, const auto& b) { return std::abs(a.first - mean) < std::abs(b.first - mean); });
    std::vector<long> chosen;
    for (const auto& [runout, i] : byRunout)
        if (static_cast<int>(chosen.size()) < count && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
    if (static_cast<int>(chosen.size()) < count)
        throw InputError(where, "choose: the study " + study.string() + " has only " + std::to_string(chosen.size()) +
                                    " realisations of " + factor + ", fewer than count " + std::to_string(count));
    return chosen;
}

class CohesionFieldFactor : public StudyFactor {
public:
    CohesionFieldFactor(const std::string& name, const Dictionary& d, const StudyContext& context) : StudyFactor(name, d)
    {
        const auto baseDict = context.baseCase / fieldDict;
        if (!std::filesystem::is_regular_file(baseDict))
            throw InputError(d.where(), "factor " + name + ": the base case has no " + baseDict.string());
        const Dictionary base = Dictionary::readFile(baseDict);

        std::vector<EntryEdit> overrides;
        Dictionary overridden;
        if (d.found("set")) {
            for (const Entry& e : d.subDict("set").entries()) {
                if (e.isDictionary()) throw InputError(e.where, "set: give entries (key value;), not sub-dictionaries");
                const std::string text = valueText(e.values);
                overrides.push_back({fieldDict, e.key, text});
                overridden.set(e.key, Value::word(text));
            }
            d.subDict("set").markAllUsed();
        }

        if (d.getOrDefault<bool>("uniform", false)) {
            for (const char* k : {"first", "count", "choose"})
                if (d.found(k)) throw InputError(d.entry(k).where, std::string("factor ") + name + ": uniform true takes no " + k);
            FactorLevel l;
            l.name = folderSafeName(name + "Uniform");
            l.value = "uniform";
            l.group = "uniform";
            l.edits = overrides;
            l.edits.push_back({fieldDict, "mode", "uniform"});
            l.record.set("mode", Value::word("uniform"));
            levels_.push_back(std::move(l));
            return;
        }

        std::vector<long> realisations;
        if (d.found("choose")) {
            if (d.found("first")) throw InputError(d.entry("first").where, "factor " + name + ": give first or choose, not both");
            const Dictionary& c = d.subDict("choose");
            std::filesystem::path study = c.get<std::string>("study");
            if (study.is_relative()) study = context.studyRoot / study;
            const int count = c.get<int>("count", Range::atLeast(1));
            const std::string from = c.getOrDefault<std::string>("factor", name);
            realisations = realisationsNearestTheMean(study, from, count, c.where());
        } else {
            const long first = d.getOrDefault<long>("first", 0, Range::nonNegative());
            const long count = d.get<long>("count", Range::inRange(1, 1000000));
            realisations.resize(count);
            std::iota(realisations.begin(), realisations.end(), first);
        }
        const long last = *std::max_element(realisations.begin(), realisations.end());
        const std::size_t width = std::max<std::size_t>(3, std::to_string(last).size());
        for (const long i : realisations) {
            std::string index = std::to_string(i);
            index.insert(0, width - index.size(), '0');
            FactorLevel l;
            l.name = folderSafeName(name + index);
            l.value = std::to_string(i);
            l.group = l.name;
            l.edits = overrides;
            l.edits.push_back({fieldDict, "mode", "random"});
            l.edits.push_back({fieldDict, "realization", l.value});
            l.record.setValue("realization", i);
            l.record.set("seed", base.found("seed") ? base.entry("seed").values.front().clone() : Value::word("default"));
            for (const Entry& e : overridden.entries()) l.record.set(e.key, e.values.front().clone());
            levels_.push_back(std::move(l));
        }
    }
    std::string valueKind() const override { return "realisation"; }
};

const bool registered = StudyFactorRegistry::add(
    "cohesionField", "realisations of the base case's random cohesion field (setCohesionFieldDict), or uniform",
    [](const std::string& name, const Dictionary& d, const StudyContext& c) { return std::make_unique<CohesionFieldFactor>(name, d, c); });

} // namespace

} // namespace periSlide
