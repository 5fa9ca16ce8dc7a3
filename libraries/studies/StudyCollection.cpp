#include "studies/StudyCollection.hpp"

#include "core/FoamFile.hpp"
#include "statistics/StudyFigures.hpp"
#include "studies/MemberRun.hpp"
#include "studies/Study.hpp"

#include <algorithm>
#include <set>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

void addNumbers(const Dictionary& d, std::map<std::string, double>& scalars)
{
    for (const Entry& e : d.entries())
        if (!e.isDictionary() && e.values.size() == 1 && e.values[0].isNumber()) scalars[e.key] = d.get<double>(e.key);
}

} // namespace

StudyResults readStudyResults(const fs::path& root)
{
    const StudyManifest manifest = StudyManifest::read(root);
    StudyResults results;
    for (const auto& m : manifest.members) {
        const fs::path dir = memberPath(root, m.name);
        if (memberState(dir) != MemberState::finished) continue;
        StudyMember r;
        r.name = m.name;
        r.group = m.group;
        for (const auto& [f, v] : m.factors) r.factors[f] = v;
        addNumbers(readDictionaryFile(dir / "postProcessing" / "runout" / "runoutSummary"), r.scalars);
        // A member that checks its slope by limit equilibrium (slopeStability) adds its numbers: the
        // factor of safety, the yield acceleration, Newmark's and the particles' displacements.
        const fs::path limitEquilibrium = dir / "postProcessing" / "slopeStability" / "slopeStabilitySummary";
        if (fs::exists(limitEquilibrium)) addNumbers(readDictionaryFile(limitEquilibrium), r.scalars);
        const fs::path cloud = dir / "constant" / "particles" / "cloudProperties";
        if (fs::exists(cloud)) r.scalars["nParticles"] = readDictionaryFile(cloud).get<double>("nParticles");
        results.members.push_back(std::move(r));
    }
    return results;
}

std::size_t collectStudy(const fs::path& root, std::ostream& log)
{
    const StudyManifest manifest = StudyManifest::read(root);
    const StudyResults results = readStudyResults(root);
    std::size_t counts[5] = {};
    std::vector<std::string> failed;
    for (const auto& m : manifest.members) {
        const MemberState s = memberState(memberPath(root, m.name));
        ++counts[static_cast<int>(s)];
        if (s == MemberState::failed) failed.push_back(m.name);
    }
    log << "Members: " << counts[static_cast<int>(MemberState::finished)] << " finished, "
        << counts[static_cast<int>(MemberState::running)] << " running, " << counts[static_cast<int>(MemberState::interrupted)]
        << " interrupted, " << counts[static_cast<int>(MemberState::pending)] << " pending, " << failed.size() << " failed";
    for (const auto& f : failed) log << (f == failed.front() ? ": " : " ") << f;
    log << "\n";
    if (results.members.empty()) throw Error("no member of the study has finished yet: nothing to collect (pdStudy run first)");

    FigureOptions options;
    // Sweeps and coupled figures as system/studyDict's collect says, or a sweep of the one numeric
    // entry factor there is (realisation numbers are no sweep).
    options.chooseFromData = false;
    const Dictionary studyDict = readDictionaryFile(root / "system" / "studyDict");
    if (studyDict.found("collect")) {
        const Dictionary& c = studyDict.subDict("collect");
        options.sweptFactor = c.getOrDefault<std::string>("sweep", "");
        options.sweptScalar = c.getOrDefault<std::string>("against", "");
        if (c.found("coupled")) {
            const auto pair = c.get<std::vector<std::string>>("coupled");
            if (pair.size() != 2) throw InputError(c.valueLocation("coupled"), "coupled: give two factors, (recordFactor seriesFactor)");
            options.recordFactor = pair[0];
            options.seriesFactor = pair[1];
        }
        options.statistics.bootstrap.resamples =
            c.getOrDefault<std::size_t>("bootstrapResamples", options.statistics.bootstrap.resamples, Range::inRange(1, 10000000));
        options.statistics.bootstrap.level =
            c.getOrDefault<double>("confidenceLevel", options.statistics.bootstrap.level, Range::inRange(0, 1).openBelow().openAbove().meaning("(e.g. 0.95)"));
        c.checkAllKeysUsed("pdStudy collect");
        for (const auto& f : {options.sweptFactor, options.recordFactor, options.seriesFactor})
            if (!f.empty() && std::find(manifest.factorNames.begin(), manifest.factorNames.end(), f) == manifest.factorNames.end())
                throw InputError(c.where(), "collect: '" + f + "' is not a factor of the study" +
                                                [&] {
                                                    const std::string g = closestMatch(f, manifest.factorNames);
                                                    return g.empty() ? std::string() : "; did you mean '" + g + "'?";
                                                }());
    }
    if (options.sweptFactor.empty() && options.sweptScalar.empty() && options.recordFactor.empty() &&
        manifest.numericFactors.size() == 1) {
        std::set<std::string> levels;
        for (const auto& m : results.members) levels.insert(m.factors.at(manifest.numericFactors.front()));
        if (levels.size() >= 3) options.sweptFactor = manifest.numericFactors.front();
    }
    const fs::path dir = root / "postProcessing" / "study";
    try {
        writeStudyStatistics(dir, results, options.statistics, log);
        writeStudyFigures(dir, results, options, log);
    } catch (const InputError&) {
        throw;
    } catch (const Error& e) {
        // A figure asked for what the members do not have (a scalar, a factor): say where it was asked.
        if (!studyDict.found("collect")) throw;
        throw InputError(studyDict.subDict("collect").where(), e.what());
    }
    return results.members.size();
}

} // namespace periSlide
