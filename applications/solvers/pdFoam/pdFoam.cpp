// pdFoam: the explicit NOSBPD solver (bond-associated correspondence model, or the classic one with
// a zero-energy stabilisation: `formulation` in constant/peridynamicProperties; Hughes-Winget stress
// update, velocity Verlet). Reads constant/particles, constant/materialProperties,
// constant/peridynamicProperties, constant/g, constant/groundMotion (when a stage shakes) and
// system/controlDict; writes the fields D, U, sigma, damage, failed, the material's output variables
// (or those of writeFields) into every write time and restart/ into every restartInterval's, keeping
// what purgeWrite and purgeRestart say (SolverSettings.hpp).

#include "constitutive/ConstitutiveModel.hpp"
#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/FoamFile.hpp"
#include "particles/ParticleOrdering.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/SolverMemoryEstimate.hpp"

#include <omp.h>

#include <iomanip>
#include <iostream>

using namespace periSlide;

template <int Dim> int solve(const Case& c, const ParticleCloud& cloud)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const Dictionary& control = c.controlDict();
    c.outputSettings(); // marks writeFormat, writePrecision, timePrecision as read
    const SolverSettings settings = SolverSettings::read(control);

    const Dictionary materialDict = readDictionaryFile(c.constant() / "materialProperties");
    auto material = ConstitutiveModelRegistry::New(materialDict);
    materialDict.checkAllKeysUsed("pdFoam");
    const Dictionary pdDict = readDictionaryFile(c.constant() / "peridynamicProperties");
    const auto properties = PeridynamicProperties::read(pdDict, cloud.dx);
    material->regularise(properties.horizon); // a softening per unit displacement, over a band tied to delta
    const Dictionary gDict = readDictionaryFile(c.constant() / "g");
    const Vec g = gDict.get<Vec>("value");
    gDict.markUsed("dimensions");
    gDict.checkAllKeysUsed("pdFoam");
    std::cout << "Read " << (c.constant() / "materialProperties").string() << ": " << material->describe() << "\n"
              << "Read " << (c.constant() / "peridynamicProperties").string() << ": " << properties.describe() << "\n"
              << "Read " << (c.constant() / "g").string() << ": g = (" << g.transpose() << ") m/s^2\n";

    // Gravity, constraints, ground, contact and the base excitation (read before the families are built,
    // so that a mistake in them is reported at once).
    SolverSetup<Dim> setup = SolverSetup<Dim>::read(c, cloud, settings, g);

    // The bonds and bytes estimated before any is allocated (a dx or horizon far off is refused here).
    const char* horizonKey = pdDict.findEntry("horizon") ? "horizon" : "horizonFactor";
    requireSolverMemory(cloud, properties, pdDict.findEntry(horizonKey) ? pdDict.valueLocation(horizonKey) : pdDict.where());
    std::cout << "Building families and the reference configuration ..." << std::endl;
    ExplicitSolver<Dim> solver(cloud, properties, std::move(material), std::move(setup));
    auto& model = solver.model();
    solver.setup().failure = MaterialFailure<Dim>::read(pdDict, properties, model); // refers to the model
    pdDict.checkAllKeysUsed("pdFoam");
    std::cout << "    " << model.nParticles() << " particles, " << model.nBonds() << " bonds, " << model.storageSummary() << ", "
              << omp_get_max_threads() << " OpenMP threads\n";
    if (!inBandwidthReducingOrder(cloud))
        std::cout << "    note: the particles are not in the order blockParticles writes (column by column along the longest "
                     "side); renumberParticles puts them in it, with their fields: neighbours closer in memory run faster, "
                     "on several threads most\n";
    const auto& set = solver.setup();
    if (set.failure) std::cout << "    " << set.failure->describe() << "\n";
    for (const auto& d : set.boundaryConditions.descriptions()) std::cout << "    boundary " << d << "\n";
    if (set.ground) std::cout << "    " << set.ground->describe() << "\n";
    if (solver.contact()) std::cout << "    " << solver.contact()->describe() << "\n";
    if (set.baseExcitation) std::cout << set.baseExcitation->describe() << "\n";
    control.checkAllKeysUsed("pdFoam");

    const double cfl = solver.cflTimeStep(), stable = solver.stableTimeStep();
    const double wanted = settings.deltaT > 0 ? settings.deltaT : 0.5 * stable;
    std::cout << "Time step: CFL dx/c_p = " << cfl << " s, stability bound 2/omega_max = " << stable << " s (power iteration"
              << (solver.contact() ? ", with the contact springs' bound" : "") << "); deltaT = " << wanted << " s"
              << (settings.deltaT > 0 ? "" : " (0.5 x bound)") << "\n";
    if (wanted > stable && !settings.allowUnstableDeltaT)
        throw InputError(control.entry("deltaT").where,
                         "deltaT " + formatNumber(wanted) + " s is above the stable time step " + formatNumber(stable) + " s" +
                             (solver.contact() ? " (with the contact springs: a smaller contact stiffnessFactor raises it)" : "") +
                             " (set allowUnstableDeltaT true to insist)");
    // Write times on whole steps (writeControl runTime): the step shortened once, never lengthened.
    const auto [dt, why] = settings.adjustedDeltaT(wanted);
    if (!why.empty()) std::cout << std::setprecision(9) << "    deltaT = " << dt << " s: " << why << "\n" << std::setprecision(6);
    std::cout << settings.describeOutput(dt, solver.outputFieldNames()) << "\n"; // (an unknown writeFields name stops here)
    // A step count the step counter holds (an endTime of 1e300 s would wrap it).
    if (!(settings.endTime / dt < 0x1p62))
        throw InputError(control.valueLocation("endTime"), "endTime " + formatNumber(settings.endTime) + " s is " + formatNumber(settings.endTime / dt) +
                                                                " steps of " + formatNumber(dt) + " s: more than the 2^62 a run counts");

    bool resumed = false;
    if (settings.startFromLatestTime) {
        const auto times = c.times();
        for (auto it = times.rbegin(); it != times.rend() && !resumed; ++it)
            if (std::filesystem::exists(c.timePath(it->name) / "restart" / "restartProperties")) {
                solver.readRestart(c.timePath(it->name) / "restart");
                std::cout << "Resuming from " << (c.timePath(it->name) / "restart").string() << " (step "
                          << solver.state().step << ")\n";
                resumed = true;
            }
        if (!resumed) std::cout << "startFrom latestTime: no restart state found, starting at t = 0\n";
    }
    if (!resumed) {
        std::cout << "Material properties per particle:\n";
        solver.applyParticleFields(readParticlePropertyFields(c, solver.model().material(), cloud.size(), std::cout));
        const auto& st = settings.stages.front();
        solver.initialiseAccelerations(solver.bodyAcceleration(st, 0.0));
        std::cout << "Stage " << st.name << " starts at step 0\n";
    }
    const auto end = settings.endSteps(dt);
    std::cout << "Running to endTime " << settings.endTime << " s (" << end.fullSteps << " steps";
    if (end.lastStep > 0)
        std::cout << std::setprecision(9) << " and a last step shortened to " << end.lastStep
                  << " s: endTime is not a whole number of steps" << std::setprecision(6);
    std::cout << ")\n";
    solver.run(settings, dt, &c, std::cout);
    return 0;
}

int main(int argc, char** argv)
{
    return runApplication("pdFoam", [&] {
        ArgumentParser args("pdFoam", "explicit non-ordinary state-based peridynamics solver (bond-associated or classic correspondence)");
        args.parse(argc, argv);
        args.printBanner(std::cout);
        const Case c(args.casePath());
        const ParticleCloud cloud = readParticleCloud(c);
        std::cout << "Read " << c.particlesPath().string() << ": " << cloud.size() << " particles, nDim " << cloud.nDim
                  << ", dx " << cloud.dx << "\n";
        return cloud.nDim == 3 ? solve<3>(c, cloud) : solve<2>(c, cloud);
    });
}
