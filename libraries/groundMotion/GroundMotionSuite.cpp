#include "groundMotion/GroundMotionSuite.hpp"

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "groundMotion/Integration.hpp"

#include <algorithm>
#include <cctype>

namespace periSlide {

std::vector<std::filesystem::path> suiteRecordFiles(const Dictionary& s, const std::filesystem::path& root)
{
    std::vector<std::filesystem::path> files;
    for (const std::string& f : s.getOrDefault<std::vector<std::string>>("records", {})) {
        files.push_back(std::filesystem::absolute(std::filesystem::path(f).is_relative() ? root / f : std::filesystem::path(f)).lexically_normal());
        if (!std::filesystem::is_regular_file(files.back()))
            throw InputError(s.valueLocation("records"), "records: no file " + files.back().string());
    }
    if (s.found("recordFolder")) {
        std::filesystem::path folder = s.get<std::string>("recordFolder");
        if (folder.is_relative()) folder = root / folder;
        if (!std::filesystem::is_directory(folder)) throw InputError(s.entry("recordFolder").where, "no folder " + folder.string());
        std::vector<std::filesystem::path> found;
        for (const auto& e : std::filesystem::directory_iterator(folder)) {
            std::string ext = e.path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
            if (ext == ".AT2") found.push_back(std::filesystem::absolute(e.path()).lexically_normal());
        }
        std::sort(found.begin(), found.end());
        if (found.empty()) throw InputError(s.entry("recordFolder").where, "no .AT2 file in " + folder.string());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

namespace {

PulseClassification classifyMotion(const LoadedMotion& m)
{
    return classifyPulse(integrateTrapezoidal(m.acceleration.values, m.acceleration.dt), m.acceleration.dt);
}

} // namespace

std::vector<SuiteMember> loadGroundMotionSuite(const Dictionary& s, const std::filesystem::path& root, std::ostream& log,
                                               bool classifyRecords)
{
    std::vector<SuiteMember> members;
    for (const auto& f : suiteRecordFiles(s, root)) {
        Dictionary r;
        r.setValue("file", f.string());
        SuiteMember m;
        m.motion = loadRecordMotion(r, root);
        m.group = "records";
        m.recordFile = f;
        if (classifyRecords) m.classification = classifyMotion(m.motion);
        members.push_back(std::move(m));
    }
    for (const std::string& group : s.subDictKeys()) {
        const Dictionary& syn = s.subDict(group);
        const auto count = syn.get<int>("count", Range::inRange(1, 1000000).meaning("(motions)"));
        const auto first = syn.getOrDefault<std::uint64_t>("firstSeed", 1);
        syn.markUsed("seed");
        const Entry* modelEntry = syn.findEntry("model");
        const bool pulseModel = modelEntry && modelEntry->values.size() == 1 && modelEntry->values[0].text == "pulse";
        const std::string expected =
            syn.getWordOrDefault("expectedClass", pulseModel ? "pulse-like" : "non-pulse", {"pulse-like", "non-pulse", "any"});
        const std::string policy = syn.getWordOrDefault("classMismatch", "flag", {"flag", "skip", "replace"});
        int accepted = 0;
        for (std::uint64_t seed = first; accepted < count; ++seed) {
            if (seed >= first + 10 * static_cast<std::uint64_t>(count))
                throw InputError(syn.where(), "suite group " + group + ": only " + std::to_string(accepted) + " of " +
                                                  std::to_string(count) + " members are " + expected + " in " +
                                                  std::to_string(10 * count) + " seeds; change its parameters");
            SuiteMember m;
            m.motion = loadSyntheticMotion(syn, seed);
            if (group != "synthetic") m.motion.name = group + "-seed" + std::to_string(seed);
            m.group = group;
            m.seed = seed;
            m.syntheticGroup = &syn;
            m.classification = classifyMotion(m.motion);
            if (expected != "any" && toString(m.classification.pulseClass) != expected) {
                m.note = "class mismatch: " + toString(m.classification.pulseClass) + " (PI " +
                         std::to_string(m.classification.pulseIndicator) + ", " + m.classification.reason + "), group " + group +
                         " asks " + expected;
                log << "    " << m.motion.name << ": " << m.note
                    << (policy == "flag" ? " (flagged)" : policy == "skip" ? " (skipped)" : " (replaced by the next seed)") << '\n';
                if (policy != "flag") {
                    if (policy == "skip") ++accepted;
                    continue;
                }
            }
            ++accepted;
            members.push_back(std::move(m));
        }
    }
    if (members.empty()) throw InputError(s.where(), "the suite has no members (records, recordFolder or synthetic groups)");
    return members;
}

void prepareGroundMotionSuite(std::vector<SuiteMember> members, const GroundMotionPreparer& preparer, const Case& c,
                              std::ostream& log)
{
    const auto outRoot = c.postProcessing("groundMotion");
    std::vector<std::string> lines{infoHeader()};
    for (std::size_t i = 0; i < members.size(); ++i) {
        const std::string name = members[i].motion.name;
        log << "Member " << i + 1 << " of " << members.size() << ": " << name << '\n';
        const PreparedGroundMotion p = preparer.prepare(std::move(members[i].motion));
        lines.push_back(preparer.write(p, c.constant() / "groundMotions" / name, outRoot / name, log));
        if (!members[i].note.empty()) lines.back() += " | " + members[i].note;
    }
    writeFileAtomically(outRoot / "suiteSummary", [&](std::ostream& os) {
        for (const auto& l : lines) os << l << '\n';
    });
    log << "Wrote " << (outRoot / "suiteSummary").string() << " (" << members.size() << " members)\n";
}

} // namespace periSlide
