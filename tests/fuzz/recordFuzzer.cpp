// libFuzzer target: the ground-motion record readers (groundMotion/RecordReader) and the
// conversion to an SI accelerogram (groundMotion/GroundMotionRecord). The input is a record file;
// it is read as a PEER AT2/VT2/DT2 file, as a two-column file and as a value list (header lines
// from the first byte). Any exception other than periSlide::Error, and any sanitizer report, is a
// finding.

#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "groundMotion/GroundMotionRecord.hpp"
#include "groundMotion/RecordReader.hpp"

using namespace periSlide;

namespace {

template <class Read> void tryRead(Read read)
{
    try {
        const GroundMotionRecord rec = read();
        (void)rec.label();
        (void)rec.duration();
        (void)toAccelerogram(rec);
    } catch (const Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const auto path = fuzz::input().write("record.AT2", data, size);
    tryRead([&] { return readPeerRecord(path); });
    tryRead([&] { return readTwoColumnRecord(path, "cm/s^2"); });
    tryRead([&] { return readTwoColumnRecord(path, "cm/s", MotionQuantity::velocity); });
    const int headerLines = size > 0 ? data[0] % 8 : 0;
    tryRead([&] { return readValueListRecord(path, headerLines, 0.01, "g"); });
    tryRead([&] { return readValueListRecord(path, headerLines, 0.005, "cm", MotionQuantity::displacement); });
    return 0;
}
