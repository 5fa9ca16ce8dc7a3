#include "postProcessing/DisplacementField.hpp"

#include "core/Error.hpp"

#include <filesystem>

namespace periSlide {

std::optional<std::vector<Vector3>> readDisplacementField(const Case& c, const std::string& timeName, std::size_t nParticles)
{
    const auto file = c.timePath(timeName) / "D";
    if (!std::filesystem::exists(file)) return std::nullopt;
    auto D = readField<Vector3>(file);
    if (D.size() != nParticles)
        throw IOError(file.string(), "holds " + std::to_string(D.size()) + " displacements for " + std::to_string(nParticles) +
                                         " particles");
    return D;
}

} // namespace periSlide
