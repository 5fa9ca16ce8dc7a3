#pragma once
// The material interface of the solver. Stress lives per bond (the bond-associated deformation
// gradient gives every bond its own kinematics, section 2.2), so a model integrates one bond at a
// time: it receives the objective (already rotated, eq. 45) Cauchy stress and the strain increment
// of the step (eq. 41) and returns the new stress (eq. 43-44), updating its own internal variables.
//
// The per-bond state is generic so that every model fits the same storage: the full 3x3 Cauchy
// stress (plane strain keeps sigma_zz) plus nInternalVariables() doubles (e.g. plastic strain,
// hardening variables of Drucker-Prager). The objective rotation itself (Hughes-Winget) is the
// same for every model and lives in HughesWinget.hpp, outside the models.
//
// Models are chosen by name (`model linearElastic;`) through ConstitutiveModelRegistry: a new
// model is one new .cpp file with a static registration.

#include "constitutive/InternalVariables.hpp"
#include "core/Dictionary.hpp"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace periSlide {

class ConstitutiveModel {
public:
    virtual ~ConstitutiveModel() = default;

    /// The name the model is registered under (as written in constant/materialProperties).
    virtual std::string type() const = 0;
    /// Mass density rho (kg/m^3): particle masses are rho V.
    virtual double density() const = 0;
    /// Elastic moduli, for time-step estimates and wave speeds.
    virtual double bulkModulus() const = 0;
    virtual double shearModulus() const = 0;
    /// The constrained (P-wave) modulus M = K + 4G/3: plane strain and 3D alike.
    double pWaveModulus() const { return bulkModulus() + 4.0 * shearModulus() / 3.0; }
    /// Young's modulus and Poisson's ratio of the same isotropic elasticity.
    double youngsModulus() const { return 9.0 * bulkModulus() * shearModulus() / (3.0 * bulkModulus() + shearModulus()); }
    double poissonsRatio() const
    {
        return (3.0 * bulkModulus() - 2.0 * shearModulus()) / (2.0 * (3.0 * bulkModulus() + shearModulus()));
    }

    /// How many internal variables each bond carries, their names (for restart files and output)
    /// and their initial values.
    virtual int nInternalVariables() const { return 0; }
    virtual std::vector<std::string> internalVariableNames() const { return {}; }
    virtual void initialiseInternalVariables(InternalVariables /*q*/) const {}

    /// Per-particle property fields (e.g. a random cohesion field from setCohesionField, written
    /// to 0/cohesion) that override the uniform value of constant/materialProperties: their names,
    /// and how one field value sets a bond's internal variables (called once per bond of the
    /// particle, before the first step; a restart keeps the bonds' own values instead).
    virtual std::vector<std::string> particleFieldNames() const { return {}; }
    virtual void applyParticleField(const std::string& /*name*/, double /*value*/, InternalVariables /*q*/) const {}
    /// Internal variables worth writing per particle at each write time (averaged over its bonds),
    /// e.g. the equivalent plastic strain.
    virtual std::vector<std::string> outputVariableNames() const { return {}; }

    /// Called by the solver with the horizon delta (m) before the first step: a material whose
    /// softening is given per unit displacement across a shear band (a length) turns it into its
    /// moduli per unit strain here, the band's width tied to delta, so that the energy a band
    /// dissipates does not shrink with the particle spacing. Others ignore it.
    virtual void regularise(double /*horizon*/) {}

    /// An over-nonlocal internal variable (Vermeer & Brinkgreve 1994; Galavi & Schweiger 2010): the
    /// bonds' variable `source` (e.g. the equivalent plastic strain), and `target`, which the solver
    /// sets before every step, from the previous step's values (explicit), to
    ///   q[target] = weight (<v>_delta - v),   v = q[source] of the bond,
    /// <v>_delta the family average (peridynamics/NonlocalAverage) of the particles' mean v over their
    /// intact bonds; the model then drives its strength with v + q[target] = (1 - weight) v + weight <v>.
    /// target < 0 (the default): none.
    struct NonlocalVariable {
        int source = -1, target = -1;
        double weight = 0;
    };
    virtual NonlocalVariable nonlocalVariable() const { return {}; }
    /// Eq. 43-44: stress <- stress + Delta sigma(strainIncrement, q). `stress` enters as the
    /// objective (rotated) stress of the previous step and leaves as the stress of the new step;
    /// `q` holds this bond's nInternalVariables() values. Called concurrently for different bonds:
    /// implementations must not modify the model object.
    virtual void integrate(const Eigen::Matrix3d& strainIncrement, Eigen::Matrix3d& stress, InternalVariables q) const = 0;

    /// Many bonds at once, for a vectorised kernel: a Batch is `width` lanes (the kernel's choice)
    /// in structure-of-arrays rows, component-major (xx xy xz yy yz zz) for both the strain
    /// increment and the stress, of which the first `count` are bonds. The internal variables are
    /// rows too: variable k of lane c at q[k * qStride + c]. All `width` lanes of every row are
    /// readable and writable and hold a valid state (lanes past `count` a copy of some bond's), so
    /// that a model may load and store whole vectors; the caller keeps only the lanes below
    /// `count`, and may find the others overwritten.
    /// With `planeStrain` the out-of-plane components are zero in every lane: the strain
    /// increments' xz, yz and zz, and the stress's xz and yz, which the caller then need not fill,
    /// and which a model must take as zero, neither reading nor writing those rows (plane strain:
    /// they start at zero, and with zero xz, yz increments and a rotation about z nothing makes
    /// them otherwise).
    struct Batch {
        int width = 0; // lanes in every row
        int count = 0; // of them bonds: count <= width
        bool planeStrain = false;
        double* strainIncrement[6] = {}; // row k: `width` lanes of component k
        double* stress[6] = {};
        double* q = nullptr; // (none for a model without internal variables)
        std::size_t qStride = 0;
        InternalVariables variables(int lane) const { return {q ? q + lane : nullptr, qStride}; }
    };
    /// A NEW MATERIAL NEEDS ONLY THE SCALAR integrate() ABOVE. This default runs it lane by lane
    /// (count of them), which is correct for every model; a model may override it with a
    /// vectorised update for speed (DruckerPrager does, in DruckerPragerBatch.cpp) that must give
    /// the scalar result lane by lane (tests/constitutive: a batch against the scalar update).
    virtual void integrate(const Batch& batch) const;

    /// Complementary elastic energy density 1/2 sigma : D^-1 : sigma (J/m^3) of a stress, for energy
    /// balances; models with plastic strain report the elastic part only.
    virtual double elasticEnergyDensity(const Eigen::Matrix3d& stress) const;

    /// One line describing the model and its parameters, for the log.
    virtual std::string describe() const = 0;

    /// The model's elastic part alone: the same density and elastic moduli, no yielding. A geostatic
    /// stage with `elasticOnly true` integrates with it (the elastic gravity turn-on of geotechnical
    /// codes), so that a slope near failure carries its weight before the full model applies. It
    /// leaves the bonds' internal variables alone.
    virtual std::unique_ptr<ConstitutiveModel> elasticPart() const;
};

/// The rows of a Batch of Width lanes held by value (a kernel's, or a test's, local storage):
/// view() is the Batch over them.
template <int Width> struct BatchArrays {
    int count = 0;
    bool planeStrain = false;
    double strainIncrement[6][Width];
    double stress[6][Width];
    double* q = nullptr;
    std::size_t qStride = 0;
    ConstitutiveModel::Batch view()
    {
        ConstitutiveModel::Batch b;
        b.width = Width;
        b.count = count;
        b.planeStrain = planeStrain;
        for (int k = 0; k < 6; ++k) {
            b.strainIncrement[k] = strainIncrement[k];
            b.stress[k] = stress[k];
        }
        b.q = q;
        b.qStride = qStride;
        return b;
    }
};

/// Models by name. Each model's .cpp registers itself with a static ConstitutiveModelRegistration.
class ConstitutiveModelRegistry {
public:
    using Factory = std::function<std::unique_ptr<ConstitutiveModel>(const Dictionary&)>;
    static void add(const std::string& name, Factory factory);
    static std::vector<std::string> names();
    /// The model named by `model` in `dict`, built from `dict`; an unknown name is an InputError
    /// listing the models there are. An old spelling of a name (see currentName) is still read,
    /// with a warning on std::cerr.
    static std::unique_ptr<ConstitutiveModel> New(const Dictionary& dict);
    /// The name as registered now for `name` written in an older spelling (`DruckerPrager` before
    /// the names were made lowerCamelCase like the others, `druckerPrager`), else `name` itself.
    static std::string currentName(const std::string& name);
};

struct ConstitutiveModelRegistration {
    ConstitutiveModelRegistration(const std::string& name, ConstitutiveModelRegistry::Factory factory)
    {
        ConstitutiveModelRegistry::add(name, std::move(factory));
    }
};

} // namespace periSlide
