#pragma once
// Where a motion comes from, as a dictionary says it, chosen by name (`motion` of
// prepareGroundMotionDict, and its sub-dictionary of that name): a record file, a synthetic model,
// a harmonic motion, or any other registered source. A new source is one new .cpp file with
//
//     const bool registered = GroundMotionSourceRegistry::add("name", "one line",
//         [](const Dictionary& d, const std::filesystem::path& caseDir) { return std::make_unique<MySource>(d, caseDir); });
//
// (the dictionary outlives the source; the file formats of `record` are RecordFormats, RecordFormat.hpp).
//
//     record                                   synthetic
//     {                                        {
//         file    "records/RSN6.AT2";             model   stochastic;   // or pulse
//         format  auto;    // auto | peer |       seed    1;
//                          // twoColumn | valueList   deltaT  0.005;  duration 20;
//         units   g;       // twoColumn/valueList   PGA 0.3;   // g (stochastic; the raw level)
//         headerLines 0; dt 0.01;  // valueList      dominantFrequency 2.5; groundDamping 0.6;
//         quantity acceleration;   // or velocity,   filterFrequency 0.4 fg; filterDamping 0.6;
//         orientationPartner "...";  // optional: the other horizontal component (pulse orientation)
//     }                            // displacement   envelopePeakFraction 0.35; envelopeEndAmplitude 0.05;
//                                                   highPassFrequency 0.2;
//                                                   // pulse: amplitude 0.5 (m/s); frequency 0.5 (Hz);
//                                                   // gamma 2; phase 0 (deg); peakTime 5 (s);
//                                                   // background 0 (background PGA / pulse PGA)
//                                               }
// `auto` reads .AT2/.VT2/.DT2 files as PEER records and anything else as two columns.
// Every number of `synthetic` may instead be a range (low high): each seed then draws its own value
// uniformly from it, reproducibly (e.g. frequency (0.3 1.2) for a suite of pulses of varied period).

#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "groundMotion/GroundMotionRecord.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace periSlide {

class Dictionary;

struct LoadedMotion {
    GroundMotionRecord record;  // metadata (and the values as read, for records)
    Accelerogram acceleration;  // m/s^2
    std::string name;           // file stem or "<model>-seed<N>"
    std::string description;    // one line: what it is
    std::filesystem::path orientationPartner; // the other horizontal component, when given
    SourceLocation orientationPartnerWhere;   // where the dictionary gave it
};

/// One source of a motion, built from its dictionary.
class GroundMotionSource {
public:
    virtual ~GroundMotionSource() = default;
    /// The motion; `seed` replaces the dictionary's seed where the source draws one (suites).
    virtual LoadedMotion load(std::optional<std::uint64_t> seed = std::nullopt) const = 0;
};

/// Sources by name: (the source's dictionary, the folder relative file names are taken from).
using GroundMotionSourceRegistry = Registry<GroundMotionSource, const Dictionary&, const std::filesystem::path&>;
extern template class Registry<GroundMotionSource, const Dictionary&, const std::filesystem::path&>; // table in groundMotion

/// The motion of source `source` (an unknown name is an InputError at `where` listing the known ones).
LoadedMotion loadMotion(const std::string& source, const SourceLocation& where, const Dictionary& dict,
                        const std::filesystem::path& baseDir, std::optional<std::uint64_t> seed = std::nullopt);

/// A record file in the given (or guessed) format; `units` for the formats that need it.
GroundMotionRecord readGroundMotionFile(const std::filesystem::path& file, const std::string& format = "auto",
                                        const std::string& units = "", int headerLines = 0, double dt = 0.0,
                                        MotionQuantity quantity = MotionQuantity::acceleration);

/// From a `record { ... }` dictionary; relative file names are taken from `baseDir` (the case).
LoadedMotion loadRecordMotion(const Dictionary& dict, const std::filesystem::path& baseDir);
/// From a `synthetic { ... }` dictionary; `seed` replaces the dictionary's seed when given (suites).
LoadedMotion loadSyntheticMotion(const Dictionary& dict, std::optional<std::uint64_t> seed = std::nullopt);

} // namespace periSlide
