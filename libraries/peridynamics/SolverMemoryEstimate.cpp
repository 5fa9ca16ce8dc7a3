#include "peridynamics/SolverMemoryEstimate.hpp"

#include "core/Dictionary.hpp"
#include "core/MemoryEstimate.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

namespace {
// Measured on the seismic slope (Drucker-Prager, bond-associated): pdFoam's maximum resident set
// 27.8 MB at dx 0.49 m (2040 particles, 51996 bonds) and 97.5 MB at dx 0.245 m (8364, 223272):
// 417 B per added bond, all counted as bonds' (11 kB per added particle). Rounded up, so that the
// estimate errs on the large side.
constexpr double bytesPerBond = 700, bytesPerParticle = 4096;
} // namespace

std::string SolverMemoryEstimate::describe() const
{
    std::ostringstream os;
    os << std::setprecision(3) << particles << " particles x " << bondsPerParticle << " bonds each (the horizon's "
       << "measure / the mean particle volume) x " << bytesPerBond << " B per bond";
    return os.str();
}

SolverMemoryEstimate estimateSolverMemory(const ParticleCloud& cloud, const PeridynamicProperties& properties)
{
    SolverMemoryEstimate e;
    e.particles = static_cast<double>(cloud.size());
    if (cloud.size() == 0) return e;
    const double meanVolume = cloud.totalVolume() / e.particles;
    const double pi = std::acos(-1.0), d = properties.horizon;
    // In 2D a particle's volume is its area x unit thickness.
    const double horizonMeasure = cloud.nDim == 3 ? 4.0 / 3.0 * pi * d * d * d : pi * d * d;
    e.bondsPerParticle = meanVolume > 0 ? horizonMeasure / meanVolume : 0;
    e.bytes = e.particles * (bytesPerParticle + e.bondsPerParticle * bytesPerBond);
    return e;
}

void requireSolverMemory(const ParticleCloud& cloud, const PeridynamicProperties& properties, const SourceLocation& where)
{
    const SolverMemoryEstimate e = estimateSolverMemory(cloud, properties);
    requireMemory(e.bytes, e.describe(), where, "a larger dx (blockParticles) or a smaller horizon");
}

} // namespace periSlide
