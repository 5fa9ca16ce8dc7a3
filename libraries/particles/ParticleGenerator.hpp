#pragma once
// Fills the regions of system/blockParticlesDict with particles on a lattice and builds the named
// sets; what blockParticles runs. Lattice points sit at cell centres, origin + (i + 1/2) dx, so
// a rectangle aligned with the lattice holds exactly (L/dx)(H/dx) particles of volume dx^2.
// Each region's particles share its area (volume in 3D) equally, so that volumes sum to it.
// A point inside several regions belongs to the first one listed.

#include "core/Dictionary.hpp"
#include "particles/ParticleCloud.hpp"

#include <ostream>

namespace periSlide {

struct RegionSummary {
    std::string name;
    std::string material;
    std::size_t particles = 0;
    double measure = 0;      // area (2D) or volume (3D) of the region
    double nominalVolume = 0; // the lattice cell volume before scaling
};

/// A region's face normal to a lattice axis that the lattice cells' faces miss. The particles'
/// cells then end at `cellsEndAt` instead of the face, |offset| spacings short of it or beyond it
/// (the volumes keep the region's area, not its shape); on the tutorials' slopes the run-out moves
/// with that offset as the spacing changes (doc/physics.md, "The lattice's fit to the slope").
struct LatticeMisfit {
    std::string region, face;
    int axis = 0;
    double coordinate = 0;  // the face's
    double offset = 0;      // (coordinate - cellsEndAt) / spacing, in (-1/2, 1/2]
    double cellsEndAt = 0;
    double fittingDx = 0;   // the nearest dx whose cells end at the face (rows from the origin kept)
};

/// Faces off the lattice by more than this fraction of a spacing are reported.
constexpr double latticeFitTolerance = 0.02;

struct GenerationSummary {
    std::vector<RegionSummary> regions;
    std::vector<LatticeMisfit> misfits;
};

/// Generate the cloud described by `dict` (system/blockParticlesDict). Unknown keys are the
/// caller's to report (dict.checkAllKeysUsed) once this returns.
ParticleCloud generateParticles(const Dictionary& dict, GenerationSummary* summary = nullptr);

/// The report blockParticles prints: count, bounding box, total area/volume, regions, sets.
void printCloudSummary(std::ostream& os, const ParticleCloud& cloud, const GenerationSummary& summary);

} // namespace periSlide
