#pragma once
// How a study's factors combine into members (system/studyDict `design`):
//     full            every combination of the factors' levels (the first factor varies slowest);
//                     the paper's coupled design (Fig. 14: K fields x M records) is `full` over a
//                     cohesionField factor of K levels and a groundMotion factor of M
//     zip             the i-th level of every factor together (all factors have as many levels)
//     sample          `sampleCoeffs { count N; seed S; }`: N distinct combinations of `full`, drawn
//                     without replacement with the seed, in the order of `full`

#include "core/Dictionary.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace periSlide {

struct StudyDesign {
    enum class Kind { full, zip, sample };
    Kind kind = Kind::full;
    std::size_t sampleCount = 0;
    std::uint64_t sampleSeed = 1;
    SourceLocation where;

    static StudyDesign read(const Dictionary& studyDict);
    const char* name() const;
    /// The members as level indices, one per factor, given each factor's number of levels.
    std::vector<std::vector<std::size_t>> combinations(const std::vector<std::size_t>& levelCounts) const;
};

} // namespace periSlide
