#include "studies/StudyDesign.hpp"

#include <algorithm>
#include <random>

namespace periSlide {

StudyDesign StudyDesign::read(const Dictionary& d)
{
    StudyDesign s;
    const std::string kind = d.getWordOrDefault("design", "full", {"full", "zip", "sample"});
    s.where = d.found("design") ? d.valueLocation("design") : d.where();
    s.kind = kind == "zip" ? Kind::zip : kind == "sample" ? Kind::sample : Kind::full;
    if (s.kind == Kind::sample) {
        const Dictionary& c = d.subDict("sampleCoeffs");
        const auto count = c.get<std::int64_t>("count", Range::inRange(1, 1000000).meaning("(members)"));
        s.sampleCount = static_cast<std::size_t>(count);
        s.sampleSeed = c.getOrDefault<std::uint64_t>("seed", 1);
    } else if (d.found("sampleCoeffs")) {
        throw InputError(d.entry("sampleCoeffs").where, "sampleCoeffs is for design sample only");
    }
    return s;
}

const char* StudyDesign::name() const
{
    return kind == Kind::zip ? "zip" : kind == Kind::sample ? "sample" : "full";
}

std::vector<std::vector<std::size_t>> StudyDesign::combinations(const std::vector<std::size_t>& counts) const
{
    std::vector<std::vector<std::size_t>> out;
    if (counts.empty()) return {{}};
    if (kind == Kind::zip) {
        for (const std::size_t n : counts)
            if (n != counts.front())
                throw InputError(where, "design zip: every factor must have as many levels (they have " +
                                            [&] {
                                                std::string s;
                                                for (const std::size_t c : counts) s += (s.empty() ? "" : ", ") + std::to_string(c);
                                                return s;
                                            }() +
                                            ")");
        for (std::size_t i = 0; i < counts.front(); ++i) out.emplace_back(counts.size(), i);
        return out;
    }
    std::size_t total = 1;
    for (const std::size_t n : counts) total *= n;
    std::vector<std::size_t> chosen(total);
    for (std::size_t i = 0; i < total; ++i) chosen[i] = i;
    if (kind == Kind::sample) {
        if (sampleCount > total)
            throw InputError(where, "design sample: count " + std::to_string(sampleCount) + " is more than the " +
                                        std::to_string(total) + " combinations there are");
        // A partial Fisher-Yates shuffle with an explicit draw (not std::uniform_int_distribution,
        // whose algorithm differs between standard libraries), so a seed gives the same members
        // everywhere.
        std::mt19937_64 engine(sampleSeed);
        for (std::size_t i = 0; i < sampleCount; ++i) {
            const std::size_t j = i + static_cast<std::size_t>(engine() % (total - i));
            std::swap(chosen[i], chosen[j]);
        }
        chosen.resize(sampleCount);
        std::sort(chosen.begin(), chosen.end());
    }
    for (std::size_t flat : chosen) {
        std::vector<std::size_t> levels(counts.size());
        for (std::size_t f = counts.size(); f-- > 0;) {
            levels[f] = flat % counts[f];
            flat /= counts[f];
        }
        out.push_back(std::move(levels));
    }
    return out;
}

} // namespace periSlide
