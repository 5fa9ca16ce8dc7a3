// libFuzzer target: the solver's ground-motion table (core/TimeSeriesTable, constant/groundMotion).
// The input is a table file; when it reads, the table is evaluated across and beyond its range.
// Any exception other than periSlide::Error, and any sanitizer report, is a finding.

#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "core/TimeSeriesTable.hpp"

#include <cmath>

using namespace periSlide;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const auto path = fuzz::input().write("groundMotion", data, size);
    try {
        const TimeSeriesTable table = TimeSeriesTable::read(path);
        const double t0 = table.empty() ? 0.0 : table.times().front();
        const double t1 = table.endTime();
        volatile double sum = 0;
        for (int i = -2; i <= 66; ++i) sum = sum + table(t0 + (t1 - t0) * i / 64.0);
        sum = sum + table(std::nan("")) + table(INFINITY) + table(-INFINITY);
    } catch (const Error&) {
    }
    return 0;
}
