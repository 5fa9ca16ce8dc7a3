#pragma once
// The reference configuration of a case, as blockParticles writes it to constant/particles/:
//   cloudProperties   dictionary: nDim, nParticles, dx, lattice, materials, sets, bounding box
//   positions         vectorField  reference positions X (z = 0 in 2D)
//   volume            scalarField  particle volumes (area x unit thickness in 2D)
//   material          labelField   material tag (index into the `materials` list)
//   globalId          labelField   a particle's id in the whole model (for domain decomposition)
//   sets/<name>       labelField   local indices of the particles of each named set
// Data are flat arrays addressed by a local index, so that a later MPI decomposition can hold a
// region plus ghosts with a map to the global id.

#include "core/Case.hpp"
#include "core/Field.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace periSlide {

/// The spacing of a lattice's rows along y: dx, or dx sqrt(3)/2 for hexagonal rows (equilateral
/// triangles), the rows alternating by half a spacing along x.
inline double latticeRowSpacing(bool hexagonal, double dx) { return hexagonal ? dx * std::sqrt(3.0) / 2.0 : dx; }

struct ParticleCloud {
    int nDim = 2;
    double dx = 0;                          // lattice spacing
    std::string lattice = "square";
    std::vector<Vector3> positions;         // reference positions
    std::vector<double> volumes;
    std::vector<label> material;
    std::vector<label> globalId;
    std::vector<std::string> materialNames; // material tag -> name
    std::map<std::string, std::vector<label>> sets;

    std::size_t size() const { return positions.size(); }
    double totalVolume() const;
    /// Lower and upper corners of the bounding box of the positions.
    std::pair<Vector3, Vector3> boundingBox() const;
    /// The box the particles' cells fill: the bounding box of the positions widened by half a
    /// cell (dx/2, and dx sqrt(3)/4 across hexagonal rows; from the mean volume where dx is 0).
    /// On a lattice that fits its regions this is the regions' box at every spacing, so what is
    /// laid over it (the random field's grid) does not move with dx.
    std::pair<Vector3, Vector3> cellsExtent() const;
    /// The set by name; an Error lists the sets there are.
    const std::vector<label>& set(const std::string& name) const;
};

/// Write constant/particles/ (atomically, file by file; old sets that are gone are removed).
void writeParticleCloud(const Case& c, const ParticleCloud& cloud);
/// Read constant/particles/; errors name the file (e.g. run blockParticles first).
ParticleCloud readParticleCloud(const Case& c);

} // namespace periSlide
