#pragma once
// The solver's memory estimated before the families are built: bonds from the horizon and the
// particles' mean volume, bytes from what a particle and a bond hold (core/MemoryEstimate).

#include "core/Error.hpp"
#include "particles/ParticleCloud.hpp"
#include "peridynamics/PeridynamicProperties.hpp"

#include <cstdint>

namespace periSlide {

struct SolverMemoryEstimate {
    double particles = 0;
    double bondsPerParticle = 0; // neighbours within the horizon
    double bytes = 0;
    std::string describe() const;
};

SolverMemoryEstimate estimateSolverMemory(const ParticleCloud& cloud, const PeridynamicProperties& properties);

/// An InputError at `where` (the horizon's entry) when the estimate exceeds the machine's memory.
void requireSolverMemory(const ParticleCloud& cloud, const PeridynamicProperties& properties, const SourceLocation& where);

} // namespace periSlide
