// Factor `groundMotion`: the members of a ground-motion suite (records and synthetic groups, the
// syntax of prepareGroundMotionDict's `suite`, paths relative to the study), each classified after
// Baker (2007) when the study is created, and processed in each member case as the base case's
// prepareGroundMotionDict says (filter, scaling to targetPGA, ...).
//
//     motion
//     {
//         type     groundMotion;
//         groupBy  class;      // class (pulse-like / non-pulse / ambiguous, Baker 2007) | group
//                              // (the suite's group: "records" or the synthetic group's name) |
//                              // motion (each motion its own group) | none
//         suite
//         {
//             // recordFolder "/path/to/PEER/records";   // every .AT2 file in it
//             pulseLike { model pulse; count 10; firstSeed 1; frequency (0.3 1.2); gamma (1.5 3); background 0.1; }
//             nonPulse  { model stochastic; count 10; firstSeed 1; dominantFrequency (1.5 4); }
//         }
//     }

#include "groundMotion/GroundMotionSuite.hpp"
#include "studies/RecordChecksum.hpp"
#include "studies/StudyFactor.hpp"

#include <iostream>
#include <sstream>

namespace periSlide {

namespace {

const char* const motionDict = "system/prepareGroundMotionDict";

/// The keys of a suite's synthetic group that only the suite reads (not a synthetic motion).
bool suiteOnlyKey(const std::string& key)
{
    return key == "count" || key == "firstSeed" || key == "expectedClass" || key == "classMismatch" || key == "seed";
}

class GroundMotionFactor : public StudyFactor {
public:
    GroundMotionFactor(const std::string& name, const Dictionary& d, const StudyContext& context) : StudyFactor(name, d)
    {
        const auto baseDict = context.baseCase / motionDict;
        if (!std::filesystem::is_regular_file(baseDict))
            throw InputError(d.where(), "factor " + name + ": the base case has no " + baseDict.string());
        const Dictionary base = Dictionary::readFile(baseDict);
        if (base.found("suite"))
            throw InputError(base.entry("suite").where, "the base case's prepareGroundMotionDict has a suite; a study's groundMotion "
                                                        "factor " + name + " gives the members instead: remove the suite from the base case");
        const std::string groupBy = d.getWordOrDefault("groupBy", "class", {"class", "group", "motion", "none"});
        std::cout << "Factor " << name << ": loading and classifying the suite's motions ..." << std::endl;
        const std::vector<SuiteMember> members = loadGroundMotionSuite(d.subDict("suite"), context.studyRoot, std::cout);
        for (const SuiteMember& m : members) {
            FactorLevel l;
            l.name = folderSafeName(m.motion.name);
            l.value = m.motion.name;
            const std::string pulseClass = toString(m.classification.pulseClass);
            l.group = groupBy == "class" ? pulseClass : groupBy == "group" ? m.group : groupBy == "motion" ? l.name : "";
            l.record.set("name", Value::string(m.motion.name));
            l.record.set("suiteGroup", Value::string(m.group));
            l.record.set("pulseClass", Value::word(pulseClass));
            l.record.setValue("pulseIndicator", m.classification.pulseIndicator);
            l.record.setValue("pulsePeriod", m.classification.pulsePeriod);
            if (!m.note.empty()) l.record.set("note", Value::string(m.note));
            if (!m.recordFile.empty()) {
                l.record.set("file", Value::string(m.recordFile.string()));
                l.record.set("crc32", Value::string(recordChecksum(m.recordFile)));
                l.edits.push_back({motionDict, "motion", "record"});
                l.edits.push_back({motionDict, "record/file", valueText(Value::string(m.recordFile.string()))});
            } else {
                // The member's `synthetic` is the group's dictionary with the member's seed: the
                // same motion, bit for bit (ranges are drawn from the seed).
                l.record.setValue("seed", static_cast<std::int64_t>(*m.seed));
                std::ostringstream block;
                block << "{ ";
                for (const Entry& e : m.syntheticGroup->entries()) {
                    if (suiteOnlyKey(e.key)) continue;
                    if (e.isDictionary()) throw InputError(e.where, "a synthetic group takes no sub-dictionary");
                    block << e.key;
                    block << ' ' << valueText(e.values);
                    block << "; ";
                }
                block << "seed " << *m.seed << "; }";
                l.edits.push_back({motionDict, "motion", "synthetic"});
                l.edits.push_back({motionDict, "synthetic", block.str()});
                l.record.set("synthetic", Value::string(block.str()));
            }
            levels_.push_back(std::move(l));
        }
    }
    std::string valueKind() const override { return "motion"; }
};

const bool registered = StudyFactorRegistry::add(
    "groundMotion", "the members of a ground-motion suite (records, synthetic groups), classified after Baker (2007)",
    [](const std::string& name, const Dictionary& d, const StudyContext& c) { return std::make_unique<GroundMotionFactor>(name, d, c); });

} // namespace

} // namespace periSlide
