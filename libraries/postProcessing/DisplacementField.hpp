#pragma once
// The displacement field D of one time directory, as the post-processing utilities read it.

#include "core/Case.hpp"
#include "core/Field.hpp"

#include <optional>
#include <string>
#include <vector>

namespace periSlide {

/// D of <case>/<timeName>/; nothing when the time has no D; an IOError naming the file when it
/// holds another number of values than the case has particles.
std::optional<std::vector<Vector3>> readDisplacementField(const Case& c, const std::string& timeName, std::size_t nParticles);

} // namespace periSlide
