// Ground-motion source `record`: a record file in one of the RecordFormats.
//     motion record;
//     record { file "records/RSN6.AT2"; format auto; units g; quantity acceleration; }

#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/RecordFormat.hpp"

#include <memory>

namespace periSlide {

namespace {
MotionQuantity parseQuantity(const std::string& w)
{
    if (w == "velocity") return MotionQuantity::velocity;
    if (w == "displacement") return MotionQuantity::displacement;
    return MotionQuantity::acceleration;
}

class RecordMotionSource final : public GroundMotionSource {
public:
    RecordMotionSource(const Dictionary& d, const std::filesystem::path& baseDir) : dict_(d), baseDir_(baseDir) {}
    LoadedMotion load(std::optional<std::uint64_t>) const override { return loadRecordMotion(dict_, baseDir_); }

private:
    const Dictionary& dict_;
    std::filesystem::path baseDir_;
};
const bool registered = GroundMotionSourceRegistry::add(
    "record", "a record file (PEER, two columns, a value list)",
    [](const Dictionary& d, const std::filesystem::path& baseDir) { return std::make_unique<RecordMotionSource>(d, baseDir); });
} // namespace

LoadedMotion loadRecordMotion(const Dictionary& d, const std::filesystem::path& baseDir)
{
    std::filesystem::path file = d.get<std::string>("file");
    if (file.is_relative()) file = baseDir / file;
    const std::string format = d.getWordOrDefault("format", "auto", recordFormatNames());
    const std::string units = d.getOrDefault<std::string>("units", "");
    const int headerLines = d.getOrDefault<int>("headerLines", 0);
    const double dt = d.getOrDefault<double>("dt", 0.0);
    const MotionQuantity q =
        parseQuantity(d.getWordOrDefault("quantity", "acceleration", {"acceleration", "velocity", "displacement"}));
    // What the reader needs, checked here where the dictionary can say where it is wrong.
    const std::string fmt = resolvedRecordFormat(file, format);
    const auto reader = RecordFormatRegistry::create(fmt, d.where(), "record format");
    if (!reader->statesUnits()) {
        if (units.empty())
            throw InputError(d.where(), "record " + file.filename().string() + ": a " + fmt +
                                            " file does not say its units; give 'units' (g, m/s^2, cm/s^2, ...)");
        try {
            (void)unitFactorToSI(units, q);
        } catch (const Error& e) {
            throw InputError(d.entry("units").where, e.what());
        }
    }
    reader->check(d);
    LoadedMotion m;
    if (d.found("orientationPartner")) {
        m.orientationPartner = d.get<std::string>("orientationPartner");
        m.orientationPartnerWhere = d.entry("orientationPartner").where;
        if (m.orientationPartner.is_relative()) m.orientationPartner = baseDir / m.orientationPartner;
    }
    m.record = readGroundMotionFile(file, format, units, headerLines, dt, q);
    m.acceleration = toAccelerogram(m.record);
    m.name = file.stem().string();
    m.description = "record " + file.filename().string() + " (" + m.record.format +
                    (m.record.label().empty() ? "" : ": " + m.record.label()) + "; " + toString(m.record.quantity) +
                    " in " + m.record.units + ", NPTS " + std::to_string(m.record.values.size()) + ", DT " + formatNumber(m.record.dt) + " s)";
    return m;
}

} // namespace periSlide
