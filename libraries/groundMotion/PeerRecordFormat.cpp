// Record format `peer`: PEER AT2/VT2/DT2 files, which state their quantity, units and time step
// (readPeerRecord, RecordReader.hpp).

#include "groundMotion/RecordFormat.hpp"
#include "groundMotion/RecordReader.hpp"

#include <memory>

namespace periSlide {

namespace {
class PeerRecordFormat final : public RecordFormat {
public:
    std::vector<std::string> extensions() const override { return {".AT2", ".VT2", ".DT2"}; }
    bool statesUnits() const override { return true; }
    GroundMotionRecord read(const std::filesystem::path& file, const RecordFileOptions&) const override
    {
        return readPeerRecord(file);
    }
};
const bool registered = RecordFormatRegistry::add("peer", "PEER NGA AT2/VT2/DT2 (states its units and time step)",
                                                  [] { return std::make_unique<PeerRecordFormat>(); });
} // namespace

} // namespace periSlide
