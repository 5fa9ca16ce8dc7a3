// pdListTimes: the time directories of a case, one a line, OpenFOAM's foamListTimes; with -rm it
// removes them. Only numeric folders are times (constant/, system/ never are) and 0 is left out
// unless -withZero; -rm never removes 0 (the initial fields are input).

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/TimeDirectories.hpp"

#include <iostream>

using namespace periSlide;

int main(int argc, char** argv)
{
    return runApplication("pdListTimes", [&] {
        ArgumentParser args("pdListTimes",
                            "List the time directories of the case, one a line, in time order (OpenFOAM's foamListTimes),\n"
                            "without 0 unless -withZero; with -rm remove them (never 0). A -time or -latestTime that\n"
                            "selects nothing is an error listing the times there are.");
        args.addOption("time", "RANGES", "only these times, e.g. 0.5, 0.5:2, :2, 1,2,3 (to half a step)");
        args.addBoolOption("latestTime", "only the latest time directory");
        args.addBoolOption("withZero", "list the 0 time directory too");
        args.addBoolOption("rm", "remove the time directories listed (0 never)");
        args.parse(argc, argv);

        const std::filesystem::path root = args.casePath();
        if (!std::filesystem::is_directory(root)) throw IOError(root.string(), "no such case folder");
        TimeSelectOptions options;
        if (args.found("time")) options.times = TimeSelection::parse(args.option("time"));
        options.latestTime = args.found("latestTime");
        options.noZero = !args.found("withZero");
        const bool remove = args.found("rm");
        for (const auto& t : selectCaseTimes(root, options)) {
            std::cout << t.name << "\n";
            if (!remove || t.value == 0.0) continue;
            std::error_code ec;
            std::filesystem::remove_all(root / t.name, ec);
            if (ec) throw IOError((root / t.name).string(), "cannot remove it: " + ec.message());
        }
        return 0;
    });
}
