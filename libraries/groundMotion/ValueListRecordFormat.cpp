// Record format `valueList`: values only after `headerLines` lines, at the dictionary's `dt`
// (readValueListRecord, RecordReader.hpp).

#include "core/Dictionary.hpp"
#include "groundMotion/RecordFormat.hpp"
#include "groundMotion/RecordReader.hpp"

#include <memory>

namespace periSlide {

namespace {
class ValueListRecordFormat final : public RecordFormat {
public:
    void check(const Dictionary& d) const override
    {
        if (!d.found("dt")) throw InputError(d.where(), "a valueList record needs its time step: dt <s>");
        if (!(d.get<double>("dt") > 0)) throw InputError(d.entry("dt").where, "dt (s) must be positive");
        if (d.getOrDefault<int>("headerLines", 0) < 0) throw InputError(d.entry("headerLines").where, "headerLines must be >= 0");
    }
    GroundMotionRecord read(const std::filesystem::path& file, const RecordFileOptions& o) const override
    {
        return readValueListRecord(file, o.headerLines, o.dt, o.units, o.quantity);
    }
};
const bool registered = RecordFormatRegistry::add("valueList", "values only, after headerLines, at dt (units given)",
                                                  [] { return std::make_unique<ValueListRecordFormat>(); });
} // namespace

} // namespace periSlide
