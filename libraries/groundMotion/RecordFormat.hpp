#pragma once
// A ground-motion file format, chosen by name (`format` of a record { ... } dictionary, or `auto`:
// the format that claims the file's extension, two columns otherwise). A new format is one new
// .cpp file with its reader and
//
//     const bool registered = RecordFormatRegistry::add("peer", "PEER AT2/VT2/DT2", [] { return std::make_unique<PeerFormat>(); });

#include "core/Registry.hpp"
#include "groundMotion/GroundMotionRecord.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace periSlide {

class Dictionary;

/// What a record dictionary gives the reader besides the file.
struct RecordFileOptions {
    std::string units;      // empty: not given (formats that state their units need none)
    int headerLines = 0;
    double dt = 0.0;        // s; 0: not given
    MotionQuantity quantity = MotionQuantity::acceleration;
};

class RecordFormat {
public:
    virtual ~RecordFormat() = default;
    /// The extensions (upper case, with the dot) that format `auto` reads with this one.
    virtual std::vector<std::string> extensions() const { return {}; }
    /// Whether the file says its units; otherwise `units` must be given.
    virtual bool statesUnits() const { return false; }
    /// Further checks of the record dictionary (e.g. a time step it must give), as InputErrors at the key.
    virtual void check(const Dictionary&) const {}
    virtual GroundMotionRecord read(const std::filesystem::path& file, const RecordFileOptions& options) const = 0;
};

using RecordFormatRegistry = Registry<RecordFormat>;
extern template class Registry<RecordFormat>; // the table is in the groundMotion library

/// `format` with `auto` resolved by the file's extension (twoColumn where no format claims it).
std::string resolvedRecordFormat(const std::filesystem::path& file, const std::string& format);
/// "auto" and the registered formats: the words `format` may take.
std::vector<std::string> recordFormatNames();

} // namespace periSlide
