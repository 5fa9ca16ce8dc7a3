// Record format `twoColumn`: `time value` per line (readTwoColumnRecord, RecordReader.hpp); the
// units from the dictionary.

#include "groundMotion/RecordFormat.hpp"
#include "groundMotion/RecordReader.hpp"

#include <memory>

namespace periSlide {

namespace {
class TwoColumnRecordFormat final : public RecordFormat {
public:
    GroundMotionRecord read(const std::filesystem::path& file, const RecordFileOptions& o) const override
    {
        return readTwoColumnRecord(file, o.units, o.quantity);
    }
};
const bool registered = RecordFormatRegistry::add("twoColumn", "time value per line (units given)",
                                                  [] { return std::make_unique<TwoColumnRecordFormat>(); });
} // namespace

} // namespace periSlide
