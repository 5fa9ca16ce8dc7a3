#pragma once
// Per-particle material properties (section 2.8 of the method paper: a random cohesion field
// assigned to every particle). The material model names the properties it takes per particle
// (ConstitutiveModel::particleFieldNames, e.g. cohesion); a scalar field of that name in the start
// time directory 0/ overrides the uniform value of constant/materialProperties, particle by
// particle, and every bond of a particle takes its particle's value. Without such a field the
// uniform value applies. A restart keeps the bonds' own values.

#include "constitutive/ConstitutiveModel.hpp"
#include "core/Case.hpp"
#include "peridynamics/Families.hpp"

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

using ParticleFields = std::map<std::string, std::vector<double>>;

/// The fields in <case>/0/ that `model` takes per particle; reports each one (or its absence) to `log`.
ParticleFields readParticlePropertyFields(const Case& c, const ConstitutiveModel& model, std::size_t nParticles, std::ostream& log);

/// Set every bond's internal variables from its particle's field values (variable k of bond b at
/// internal[k * stride + b], as in BondState).
void applyParticlePropertyFields(const ParticleFields& fields, const ConstitutiveModel& model, const Families& families,
                                 std::size_t stride, std::vector<double>& internal);

/// The per-particle average over its intact bonds of the internal variable `name`.
std::vector<double> averageInternalVariable(const std::string& name, const ConstitutiveModel& model, const Families& families,
                                            std::size_t stride, const std::vector<double>& internal,
                                            const std::vector<std::uint8_t>& intact);

} // namespace periSlide
