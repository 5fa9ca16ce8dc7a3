// prepareGroundMotion: a PEER record or a synthetic motion -> constant/groundMotion (the base
// acceleration the solver applies as a body force in the frame of the moving base), plus
// postProcessing/groundMotion/ (processed histories, intensity measures, spectra, pulse class, figure).
// Where the case has a system/controlDict, a warning when its run would cut the motion (ShakingWindow.hpp).
//
//   prepareGroundMotion [-case DIR] [-dict FILE]      one motion, or a suite (see the dictionary)
//   prepareGroundMotion -info FILE...                  one line per record; touches no case

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/AtomicFile.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionPreparation.hpp"
#include "groundMotion/GroundMotionReport.hpp"
#include "groundMotion/GroundMotionSuite.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/PulseClassifier.hpp"
#include "groundMotion/ShakingWindow.hpp"

#include <cmath>

#include <algorithm>
#include <iostream>
#include <optional>

using namespace periSlide;

namespace {

/// A section the user may keep in the file for later (the record while running a synthetic motion):
/// mark everything in it as read, so that checkAllKeysUsed does not report it.
void ignoreSection(const Dictionary& dict, const std::string& key)
{
    dict.markUsed(key);
    if (dict.found(key) && dict.isDictionary(key)) dict.subDict(key).markAllUsed();
}

struct Options {
    Vector3 direction = Vector3::UnitX();
    ProcessingSettings processing;
    AnalysisSettings analysis;
    bool plot = true;
};

Options readOptions(const Dictionary& dict, const Case& c)
{
    Options o;
    o.direction = dict.get<Vector3>("direction");
    if (o.direction.norm() < 1e-12) throw InputError(dict.entry("direction").where, "direction must not be zero");
    auto fromControlDict = [&](const std::string& key) { return c.controlDict().get<double>(key); };
    if (dict.found("processing")) o.processing = ProcessingSettings::read(dict.subDict("processing"), fromControlDict);
    if (dict.found("analysis")) {
        const Dictionary& a = dict.subDict("analysis");
        o.analysis.damping = a.getOrDefault<double>("damping", 0.05, Range::inRange(0, 1).openAbove().meaning("(a ratio, e.g. 0.05)"));
        if (a.found("periods")) {
            const auto p = a.get<std::vector<double>>("periods");
            if (p.size() != 3 || !(p[0] > 0) || !(p[1] > p[0]) || !(p[2] >= 2) || p[2] != std::floor(p[2]))
                throw InputError(a.entry("periods").where,
                                 "periods must be (first last count) with 0 < first < last (s) and a whole count >= 2, e.g. (0.01 10 100)");
            o.analysis.periods = logSpacedPeriods(p[0], p[1], static_cast<int>(p[2]));
        }
        o.analysis.pulseIdentification = a.getOrDefault<bool>("pulseIdentification", true);
        o.plot = a.getOrDefault<bool>("plot", true);
    }
    return o;
}

void writeOutputs(const PreparedGroundMotion& p, const Options& o, const std::filesystem::path& tableFile,
                  const std::filesystem::path& outFolder, std::vector<std::string>* infoLines, const std::optional<ShakingWindow>& window)
{
    p.table.write(tableFile);
    std::cout << "    wrote " << tableFile.string() << " (" << p.table.times().size() << " rows, dt " << p.processed.dt
              << " s, to t = " << p.table.endTime() << " s; shaking ends at " << p.endOfShaking << " s)\n";
    if (window) {
        const std::string cut = motionCutWarning(*window, p.table, p.endOfShaking);
        if (!cut.empty()) std::cout << cut << '\n';
        else
            std::cout << "    applied whole by the run: stage '" << window->stage << "' from t = " << window->start << " s, the shaking to t = "
                      << window->start + p.endOfShaking << " s, before " << window->end << " s (" << window->endReason << ")\n";
    }
    // The pulse class of the motion as read (before processing and scaling: independent of targetPGA).
    GroundMotionAnalysis an = analyseGroundMotion(p.processed, o.analysis, &p.source.acceleration);
    if (!p.source.orientationPartner.empty() && o.analysis.pulseIdentification) {
        // Pulse orientation of the as-read pair (the record and its other horizontal component).
        const Accelerogram& a1 = p.source.acceleration; // the record as read, in m/s^2
        const Accelerogram a2 = toAccelerogram(readGroundMotionFile(p.source.orientationPartner));
        if (std::abs(a1.dt - a2.dt) > 1e-12 * a1.dt)
            throw InputError(p.source.orientationPartnerWhere, "orientationPartner " + p.source.orientationPartner.string() +
                                                                   " has another time step (" + std::to_string(a2.dt) + " s) than the record (" +
                                                                   std::to_string(a1.dt) + " s)");
        const std::size_t n = std::min(a1.size(), a2.size());
        auto v1 = integrateTrapezoidal(a1.values, a1.dt), v2 = integrateTrapezoidal(a2.values, a2.dt);
        v1.resize(n);
        v2.resize(n);
        an.orientedPulse = classifyPulseInStrongestOrientation(v1, v2, a1.dt);
        an.orientationPartner = p.source.orientationPartner.filename().string();
        std::cout << "    pulse in the strongest orientation (" << std::round(an.orientedPulse->angleDeg) << " deg towards "
                  << an.orientationPartner << "): " << toString(an.orientedPulse->classification.pulseClass) << ", PI "
                  << an.orientedPulse->classification.pulseIndicator << ", Tp " << an.orientedPulse->classification.pulsePeriod
                  << " s\n";
    }
    writeGroundMotionOutputs(outFolder, p.processed, an, p.source.name, p.table.description, p.endOfShaking);
    std::cout << "    wrote " << outFolder.string() << "/{timeHistory,responseSpectrum,fourierSpectrum,summary"
              << (an.pulse ? ",pulseDecomposition" : "") << "}\n";
    if (o.plot) {
        std::string message;
        const bool synthetic = p.source.record.format == "synthetic";
        const std::string title = p.source.name + (synthetic ? " (synthetic)" : ": " + p.source.record.label());
        const bool ok = plotGroundMotion(outFolder, title, o.analysis.damping, message);
        std::cout << "    " << (ok ? "wrote " : "no figure: ") << message << '\n';
    }
    std::cout << "    " << infoLine(p.source.name, p.source.record, p.processed, an) << '\n';
    if (infoLines) infoLines->push_back(infoLine(p.source.name, p.source.record, p.processed, an));
}

int info(const ArgumentParser& args)
{
    if (args.arguments().empty()) throw Error("prepareGroundMotion -info: give one or more record files");
    const std::string units = args.optionOrDefault("units", "");
    std::cout << infoHeader() << '\n';
    int failures = 0;
    for (const std::string& file : args.arguments()) {
        try {
            const GroundMotionRecord r = readGroundMotionFile(file, "auto", units);
            const Accelerogram a = toAccelerogram(r);
            std::cout << infoLine(std::filesystem::path(file).filename().string(), r, a, analyseGroundMotion(a)) << '\n';
        } catch (const Error& e) {
            std::cout << std::filesystem::path(file).filename().string() << " | ERROR: " << e.what() << '\n';
            ++failures;
        }
    }
    if (failures) std::cerr << failures << " of " << args.arguments().size() << " files could not be read\n";
    return failures ? 1 : 0;
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("prepareGroundMotion", [&] {
        ArgumentParser args("prepareGroundMotion",
                            "a PEER record or a synthetic motion -> constant/groundMotion, with intensity measures, spectra, "
                            "pulse class and a figure");
        args.addDictOption("prepareGroundMotionDict");
        args.addBoolOption("info", "print one line per record FILE (metadata, intensity measures, pulse class); no case");
        args.addOption("units", "UNITS", "with -info: the units of files that do not say (two-column files)");
        args.allowExtraArguments("FILE", "record files for -info");
        args.parse(argc, argv);
        if (args.found("info")) return info(args);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const auto dictFile = args.dictPath();
        std::cout << "Reading " << dictFile.string() << '\n';
        const Dictionary dict = Dictionary::readFile(dictFile);
        dict.markUsed("FoamFile");
        const Options o = readOptions(dict, c);
        // The run that will apply the motion: warn where it cuts the motion (system/controlDict, if any).
        std::optional<ShakingWindow> window;
        if (c.hasControlDict()) window = shakingWindow(c.controlDict());
        const auto outRoot = c.postProcessing("groundMotion");

        if (dict.found("suite")) {
            // One prepared motion per member, named after it: constant/groundMotions/<name>.
            const Dictionary& s = dict.subDict("suite");
            for (const char* k : {"motion", "record", "synthetic"}) ignoreSection(dict, k);
            std::vector<SuiteMember> members = loadGroundMotionSuite(s, c.root(), std::cout, false);
            dict.checkAllKeysUsed("prepareGroundMotion");
            std::vector<std::string> lines{infoHeader()};
            for (std::size_t i = 0; i < members.size(); ++i) {
                const std::string name = members[i].motion.name;
                std::cout << "Member " << i + 1 << " of " << members.size() << ": " << name << '\n';
                const PreparedGroundMotion p = prepareGroundMotion(std::move(members[i].motion), o.processing, o.direction);
                writeOutputs(p, o, c.constant() / "groundMotions" / name, outRoot / name, &lines, window);
                if (!members[i].note.empty()) lines.back() += " | " + members[i].note;
            }
            writeFileAtomically(outRoot / "suiteSummary", [&](std::ostream& os) {
                for (const auto& l : lines) os << l << '\n';
            });
            std::cout << "Wrote " << (outRoot / "suiteSummary").string() << " (" << members.size() << " members)\nEnd\n";
            return 0;
        }

        const std::string motion = dict.getWord("motion", {"record", "synthetic"});
        ignoreSection(dict, motion == "record" ? "synthetic" : "record"); // the other one may stay in the file
        LoadedMotion m = motion == "record" ? loadRecordMotion(dict.subDict("record"), c.root())
                                            : loadSyntheticMotion(dict.subDict("synthetic"));
        dict.checkAllKeysUsed("prepareGroundMotion");
        std::cout << "Motion: " << m.description << '\n';
        const PreparedGroundMotion p = prepareGroundMotion(std::move(m), o.processing, o.direction);
        for (const auto& step : p.steps) std::cout << "    " << step << '\n';
        std::filesystem::create_directories(c.constant());
        writeOutputs(p, o, c.constant() / "groundMotion", outRoot, nullptr, window);
        std::cout << "End\n";
        return 0;
    });
}
