// prepareGroundMotion: a PEER record or a synthetic motion -> constant/groundMotion (the base
// acceleration the solver applies as a body force in the frame of the moving base), plus
// postProcessing/groundMotion/ (processed histories, intensity measures, spectra, pulse class, figure).
// Where the case has a system/controlDict, a warning when its run would cut the motion (ShakingWindow.hpp).
//
//   prepareGroundMotion [-case DIR] [-dict FILE]      one motion, or a suite (see the dictionary)
//   prepareGroundMotion -info FILE...                  one line per record; touches no case

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionPreparer.hpp"
#include "groundMotion/GroundMotionReport.hpp"
#include "groundMotion/GroundMotionSuite.hpp"

#include <iostream>

using namespace periSlide;

namespace {

/// A section the user may keep in the file for later (the record while running a synthetic motion):
/// mark everything in it as read, so that checkAllKeysUsed does not report it.
void ignoreSection(const Dictionary& dict, const std::string& key)
{
    dict.markUsed(key);
    if (dict.found(key) && dict.isDictionary(key)) dict.subDict(key).markAllUsed();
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
        const GroundMotionPreparer preparer(dict, c);
        if (dict.found("suite")) {
            // One prepared motion per member, named after it: constant/groundMotions/<name>.
            dict.markUsed("motion");
            for (const auto& source : GroundMotionSourceRegistry::names()) ignoreSection(dict, source);
            std::vector<SuiteMember> members = loadGroundMotionSuite(dict.subDict("suite"), c.root(), std::cout, false);
            dict.checkAllKeysUsed("prepareGroundMotion");
            prepareGroundMotionSuite(std::move(members), preparer, c, std::cout);
            std::cout << "End\n";
            return 0;
        }

        const std::string motion = dict.getWord("motion", GroundMotionSourceRegistry::names());
        for (const auto& other : GroundMotionSourceRegistry::names())
            if (other != motion) ignoreSection(dict, other); // the others may stay in the file
        LoadedMotion m = loadMotion(motion, dict.entry("motion").where, dict.subDict(motion), c.root());
        dict.checkAllKeysUsed("prepareGroundMotion");
        std::cout << "Motion: " << m.description << '\n';
        const PreparedGroundMotion p = preparer.prepare(std::move(m));
        for (const auto& step : p.steps) std::cout << "    " << step << '\n';
        std::filesystem::create_directories(c.constant());
        preparer.write(p, c.constant() / "groundMotion", c.postProcessing("groundMotion"), std::cout);
        std::cout << "End\n";
        return 0;
    });
}
