#include "groundMotion/GroundMotionSource.hpp"

#include "core/Dictionary.hpp"
#include "groundMotion/RecordFormat.hpp"

#include <algorithm>
#include <cctype>

namespace periSlide {

template class Registry<GroundMotionSource, const Dictionary&, const std::filesystem::path&>;
template class Registry<RecordFormat>;

std::vector<std::string> recordFormatNames()
{
    std::vector<std::string> names{"auto"};
    for (const auto& n : RecordFormatRegistry::names()) names.push_back(n);
    return names;
}

std::string resolvedRecordFormat(const std::filesystem::path& file, const std::string& format)
{
    if (format != "auto") return format;
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    for (const auto& name : RecordFormatRegistry::names()) {
        const auto claims = RecordFormatRegistry::create(name, SourceLocation{}, "record format")->extensions();
        if (std::find(claims.begin(), claims.end(), ext) != claims.end()) return name;
    }
    return "twoColumn";
}

GroundMotionRecord readGroundMotionFile(const std::filesystem::path& file, const std::string& format, const std::string& units,
                                        int headerLines, double dt, MotionQuantity quantity)
{
    if (!std::filesystem::exists(file)) throw IOError(file.string(), "no such ground-motion file");
    const std::string fmt = resolvedRecordFormat(file, format);
    if (!RecordFormatRegistry::contains(fmt)) {
        std::string known;
        for (const auto& n : recordFormatNames()) known += (known.empty() ? "" : ", ") + n;
        throw Error("unknown record format '" + format + "' (expected " + known + ")");
    }
    const auto reader = RecordFormatRegistry::create(fmt, SourceLocation{}, "record format");
    if (!reader->statesUnits() && units.empty())
        throw Error(file.string() + ": a " + fmt + " file does not say its units; give 'units' (g, m/s^2, cm/s^2, ...)");
    return reader->read(file, {units, headerLines, dt, quantity});
}

LoadedMotion loadMotion(const std::string& source, const SourceLocation& where, const Dictionary& dict,
                        const std::filesystem::path& baseDir, std::optional<std::uint64_t> seed)
{
    return GroundMotionSourceRegistry::create(source, where, "ground-motion source", dict, baseDir)->load(seed);
}

} // namespace periSlide
