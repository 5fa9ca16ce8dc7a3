#include "peridynamics/SolverSetup.hpp"

namespace periSlide {

template <int Dim>
SolverSetup<Dim> SolverSetup<Dim>::read(const Case& c, const ParticleCloud& cloud, const SolverSettings& settings, const Vec& gravity)
{
    const Dictionary& control = c.controlDict();
    SolverSetup setup;
    setup.gravity = gravity;
    if (control.found("boundaryConditions")) setup.boundaryConditions = BoundaryConditions<Dim>(control.subDict("boundaryConditions"), cloud);
    if (control.found("rigidGround")) setup.ground = RigidGround<Dim>(control.subDict("rigidGround"));
    setup.contact = ContactSettings::read(control);
    bool shakes = false;
    for (const auto& st : settings.stages) shakes = shakes || st.groundMotion;
    if (shakes) setup.baseExcitation = readBaseExcitation<Dim>(control, c);
    else if (control.found("baseExcitation")) { // not read without a shaking stage
        control.markUsed("baseExcitation");
        control.subDict("baseExcitation").markAllUsed();
    }
    return setup;
}

template struct SolverSetup<2>;
template struct SolverSetup<3>;

} // namespace periSlide
