// pdBenchmark: bond updates per second of pdFoam's time step (bond-associated F_xi, Hughes-Winget
// stress update, force states, Verlet) on two geometries, with 1 and 2 threads:
//   slope  the seismic-slope tutorial geometry (60 m x 10 m, face from x = 40 m, dx = 0.5 m,
//          delta = 3 dx: 2000 particles), built in memory as blockParticles builds it;
//   block  a 3D cube of 46^3 = 97,336 particles, delta = 3 dx.
// A "bond update" is one bond's F_xi, stress update and force state in one step. The figure for
// the slope is also given as the time of the method paper's run (31,700 steps).
// -material picks the soil: linearElastic (default), druckerPrager (the method paper's Table 2: c 5 kPa,
// phi 15 deg, psi 0, beta 1: the seismic-slope tutorial's soil) or druckerPragerSoftening (the same soil with
// softening of c and phi, so that yielded bonds take the trigonometric path). The loading is gravity
// switched on at rest with a fixed base, so with Drucker-Prager part of the slope yields: the share of
// bonds with plastic strain at the end is printed beside the figures.
// -peridigmBlock runs only the block of Peridigm's own decks (issue 23): 20 x 20 x 20 particles,
// dx = 1 mm, delta = 3.015 dx, linear elastic, bond-associated, 100 steps; it prints the start-up
// split (families, the model's reference data, the stable time step's power iteration as pdFoam
// runs it), bond updates/s, the bytes of the model's arrays and of the bond state per bond, and
// the process's resident memory (VmRSS, VmHWM of /proc/self/status).
// It also measures the core's peak rate of double-precision fused multiply-adds and prints what the
// two pair-block products of a step (N_xi of eq. 14 and the forces, its transpose: 2 Dim^2 FMAs per
// bond pair) would take at that rate: the floor of the step time on this machine.

#include "constitutive/DruckerPrager.hpp"
#include "constitutive/LinearElastic.hpp"
#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/Dictionary.hpp"
#include "particles/ParticleGenerator.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/Families.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace periSlide;

namespace {

// The clouds as blockParticles generates them (volumes, order), so that the benchmark measures
// what the tutorial runs.
ParticleCloud generated(const std::string& blockParticlesDict)
{
    return generateParticles(Dictionary::parse(blockParticlesDict, "pdBenchmark's blockParticlesDict"));
}

// The seismic slope of the tutorial (tutorials/landslide/seismicSlope/system/blockParticlesDict).
ParticleCloud slopeCloud() { return generated("dx 0.5; regions { soil { type polygon; vertices ((0 0) (60 0) (40 10) (0 10)); } }"); }

// A cube of n^3 particles, dx = 0.1.
ParticleCloud blockCloud(int n)
{
    const std::string side = std::to_string(0.1 * n);
    return generated("dx 0.1; regions { block { type box; min (0 0 0); max (" + side + " " + side + " " + side + "); } }");
}

std::vector<int> threadCounts = {1, 2};
std::string materialName = "linearElastic";

std::unique_ptr<ConstitutiveModel> benchmarkMaterial()
{
    if (materialName == "linearElastic") return std::make_unique<LinearElastic>(2500, 30e6, 0.25);
    DruckerPrager::Parameters p; // the method paper's Table 2
    p.rho = 2500;
    p.E = 30e6;
    p.nu = 0.25;
    p.cohesion = 5e3;
    p.frictionAngle = 15;
    p.dilationAngle = 0;
    p.beta = 1; // as the tutorial (the inner cone)
    if (materialName == "druckerPragerSoftening") {
        p.Hc = -2e5;
        p.residualCohesion = 1e3;
        p.Hphi = -100;
        p.residualFrictionAngle = 10;
    }
    return std::make_unique<DruckerPrager>(p);
}

/// The share of bonds with non-zero equivalent plastic strain (Drucker-Prager only; -1 otherwise).
template <int Dim> double yieldedShare(const ExplicitSolver<Dim>& solver)
{
    const auto& bonds = solver.state().bonds;
    if (materialName == "linearElastic" || bonds.nBonds == 0) return -1;
    std::size_t n = 0;
    for (std::size_t b = 0; b < bonds.nBonds; ++b)
        n += bonds.internalVariable(b, DruckerPrager::equivalentPlasticStrain) > 0 ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(bonds.nBonds);
}

/// Double-precision fused multiply-adds per second on one core: 16 independent chains of the
/// widest vector the build targets (the register blocking of the pair products), so that neither
/// the latency of one FMA nor memory limits it.
double measurePeakFmaPerSecond()
{
    constexpr int chains = 16;
    constexpr long iterations = 20'000'000;
    // The widest vector the build targets, as a GCC vector (the pair products' own kind of code);
    // acc * a + b is fused into one FMA instruction where the target has them (GCC contracts it;
    // without, it is a multiply and an add, counted as one).
#if defined(__AVX512F__)
    constexpr int width = 8;
#elif defined(__AVX__)
    constexpr int width = 4;
#else
    constexpr int width = 2;
#endif
    using Vector = double __attribute__((vector_size(width * sizeof(double))));
    Vector acc[chains];
    for (int i = 0; i < chains; ++i) acc[i] = Vector{} + 1e-3 * i;
    const Vector a = Vector{} + 0.999999, b = Vector{} + 1e-7;
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < iterations; ++k)
        for (int i = 0; i < chains; ++i) acc[i] = acc[i] * a + b;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double sum = 0; // used, so that the loop is not optimised away
    for (int i = 0; i < chains; ++i) sum += acc[i][0];
    if (!(sum > 0)) throw Error("pdBenchmark: the FMA peak loop lost its values");
    return static_cast<double>(iterations) * chains * width / seconds;
}

// The floor of a step: N_xi's and the force states' pair products, Dim^2 FMAs a pair each.
template <int Dim> double pairProductFmas(const PeridynamicModel<Dim>& model) { return 2.0 * Dim * Dim * static_cast<double>(model.nPairs()); }

/// The peak, measured once per run: a property of the core, shared by both geometries.
double peakFmaPerSecond()
{
    static const double peak = measurePeakFmaPerSecond();
    return peak;
}

/// The time for one cache line to go from one thread's core to the other's and back (two threads
/// pass a counter to each other), in ns; 0 if the two threads did not run at the same time. On a
/// VM the two-thread figures depend on it: its virtual cores may sit on cores that share a cache or
/// on cores far apart, and the hypervisor moves them.
double coreToCoreRoundTripNs()
{
    constexpr long roundTrips = 100'000;
    struct alignas(64) Line {
        std::atomic<long> value{0};
    } line;
    std::atomic<bool> gaveUp{false};
    double seconds = 0;
    constexpr long warmUp = 1000;
    omp_set_num_threads(2);
#pragma omp parallel
    {
        const int me = omp_get_thread_num();
        if (omp_get_num_threads() == 2) {
            const auto start = std::chrono::steady_clock::now();
            auto t0 = start;
            // Thread 0 writes the odd values, thread 1 the even ones, each after seeing the other's;
            // the clock starts after the first round trips (both threads running by then).
            for (long v = me; v < 2 * (warmUp + roundTrips); v += 2) {
                if (v == 2 * warmUp + me) t0 = std::chrono::steady_clock::now();
                for (long spins = 1; line.value.load(std::memory_order_acquire) != v; ++spins)
                    if ((spins & 0xfff) == 0 && (gaveUp.load(std::memory_order_relaxed) ||
                                                 std::chrono::steady_clock::now() - start > std::chrono::seconds(2))) {
                        gaveUp = true; // the other thread is not running (an oversubscribed core)
                        break;
                    }
                if (gaveUp.load(std::memory_order_relaxed)) break;
                line.value.store(v + 1, std::memory_order_release);
            }
            if (me == 0) seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
    }
    return gaveUp || seconds == 0 ? 0.0 : seconds / roundTrips * 1e9;
}

template <int Dim> void measure(const std::string& name, const ParticleCloud& cloud, int steps, double paperSteps)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    PeridynamicProperties props;
    props.horizon = 3 * cloud.dx;
    const auto t0 = std::chrono::steady_clock::now();
    Vec g = Vec::Zero();
    g[Dim - 1] = -9.81;
    std::vector<label> base;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i][Dim - 1] < cloud.dx) base.push_back(static_cast<label>(i));
    SolverSetup<Dim> fixedBase;
    fixedBase.gravity = g;
    fixedBase.boundaryConditions.addFixed(base);
    ExplicitSolver<Dim> solver(cloud, props, benchmarkMaterial(), std::move(fixedBase));
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double dt = 0.5 * solver.cflTimeStep();
    auto& model = solver.model();
    std::cout << name << ", " << materialName << ": " << model.nParticles() << " particles, " << model.nBonds() << " bonds, "
              << model.nUniqueBlocks() << " distinct neighbourhoods, set-up " << std::setprecision(3) << setup << " s\n";
    const double productFmas = pairProductFmas(model);
    const double peak = peakFmaPerSecond();
    std::cout << "    pair-block products: " << std::setprecision(3) << productFmas / 1e6 << " M FMAs per step (without the padding of rows), "
              << productFmas / peak * 1e3 << " ms/step at this core's peak of " << peak / 1e9 << " G FMA/s";
    if (paperSteps > 0) std::cout << " (" << productFmas / peak * paperSteps << " s for " << paperSteps << " steps on one core)";
    std::cout << "\n";
    for (int threads : threadCounts) {
        omp_set_num_threads(threads);
        solver.initialiseAccelerations(g);
        solver.step(dt, 0.0, g); // warm-up
        const auto t1 = std::chrono::steady_clock::now();
        const std::clock_t c1 = std::clock();
        for (int n = 0; n < steps; ++n) solver.step(dt, 0.0, g);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        // Processor time of the whole process (all threads): on a shared machine the wall time of a
        // one-thread run includes waiting for the core, the processor time does not.
        const double cpu = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
        const double rate = static_cast<double>(model.nBonds()) * steps / wall;
        std::cout << "    " << threads << " thread" << (threads > 1 ? "s" : " ") << ": " << std::setprecision(4)
                  << wall / steps * 1e3 << " ms/step, " << rate / 1e6 << " M bond updates/s (processor time "
                  << cpu / steps * 1e3 << " ms/step, "
                  << static_cast<double>(model.nBonds()) * steps / cpu / 1e6 << " M bond updates/s of it)";
        if (paperSteps > 0) std::cout << ", " << std::setprecision(3) << wall / steps * paperSteps << " s for " << paperSteps << " steps";
        const double share = yieldedShare(solver);
        if (share >= 0) {
            // One more (untimed) step: the share of bonds that yield in it, what the fast elastic path misses.
            const std::vector<double> before = solver.state().bonds.internal;
            solver.step(dt, 0.0, g);
            const auto& bonds = solver.state().bonds;
            std::size_t yielding = 0;
            for (std::size_t b = 0; b < bonds.nBonds; ++b) {
                const std::size_t i = DruckerPrager::equivalentPlasticStrain * bonds.stride + b;
                yielding += bonds.internal[i] != before[i] ? 1 : 0;
            }
            std::cout << ", " << std::setprecision(3) << 100 * share << " % of bonds yielded, "
                      << 100.0 * static_cast<double>(yielding) / static_cast<double>(bonds.nBonds) << " % in the last step";
        }
        std::cout << "\n";
    }
}

/// The value of a "Name: N kB" line of /proc/self/status, in bytes (0 where there is none).
double procStatusBytes(const std::string& name)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(name + ":", 0) == 0) return std::stod(line.substr(name.size() + 1)) * 1024.0;
    return 0;
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Processor time of the process since c0, in s: on a loaded machine the wall time includes the
/// waits for a core.
double processorSecondsSince(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

// Peridigm's block: 20^3 particles, dx = 1 mm, delta = 3.015 dx, linear elastic (as measured
// against Peridigm 1.5's "Elastic Bond Associated Correspondence" in issue 23).
void peridigmBlock(int n, int steps)
{
    constexpr int Dim = 3;
    using Vec = Eigen::Matrix<double, Dim, 1>;
    const std::string side = formatNumber(1e-3 * n);
    const ParticleCloud cloud = generated("dx 1e-3; regions { block { type box; min (0 0 0); max (" + side + " " + side + " " + side + "); } }");
    PeridynamicProperties props;
    props.horizonFactor = 3.015;
    props.horizon = 3.015 * cloud.dx;
    const double rssBefore = procStatusBytes("VmRSS");
    auto t0 = std::chrono::steady_clock::now();
    std::clock_t c0 = std::clock();
    double familiesSeconds = 0, familiesCpu = 0;
    {
        // Timed alone, then freed, so that the resident memory below is the solver's.
        const Families families = buildFamilies(cloud.positions, Dim, props.horizon);
        familiesSeconds = secondsSince(t0);
        familiesCpu = processorSecondsSince(c0);
    }
    std::vector<label> base;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i][Dim - 1] < cloud.dx) base.push_back(static_cast<label>(i));
    SolverSetup<Dim> fixedBase;
    Vec g = Vec::Zero();
    g[Dim - 1] = -9.81;
    fixedBase.gravity = g;
    fixedBase.boundaryConditions.addFixed(base);
    t0 = std::chrono::steady_clock::now();
    c0 = std::clock();
    ExplicitSolver<Dim> solver(cloud, props, std::make_unique<LinearElastic>(2500, 30e6, 0.25), std::move(fixedBase));
    const double solverSeconds = secondsSince(t0), solverCpu = processorSecondsSince(c0);
    t0 = std::chrono::steady_clock::now();
    c0 = std::clock();
    const double stable = solver.stableTimeStep();
    const double stableSeconds = secondsSince(t0), stableCpu = processorSecondsSince(c0);
    auto& model = solver.model();
    const double nb = static_cast<double>(model.nBonds());
    std::cout << "Peridigm's block: " << n << "^3 = " << model.nParticles() << " particles, dx = 1 mm, delta = 3.015 dx, "
              << model.nBonds() << " bonds, " << model.nPairs() << " bond pairs, " << model.nUniqueBlocks()
              << " distinct neighbourhoods, linear elastic\n"
              << std::setprecision(3) << "start-up     : families " << familiesSeconds << " s (processor " << familiesCpu
              << " s; buildFamilies alone), solver " << solverSeconds << " s (processor " << solverCpu
              << " s; families again, shape tensors K_xi^-1, pair blocks, bond state), stable time step " << stableSeconds
              << " s (processor " << stableCpu << " s; pdFoam's 30 power iterations of a force evaluation: dt < " << stable
              << " s, CFL " << solver.cflTimeStep() << " s)\n";
    omp_set_num_threads(threadCounts.front());
    const double dt = 0.9 * std::min(stable, solver.cflTimeStep());
    solver.initialiseAccelerations(g);
    solver.step(dt, 0.0, g); // warm-up
    t0 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    for (int k = 0; k < steps; ++k) solver.step(dt, 0.0, g);
    const double wall = secondsSince(t0);
    const double cpu = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    std::cout << "time steps   : " << steps << " on " << threadCounts.front() << " thread(s): " << std::setprecision(4)
              << wall / steps * 1e3 << " ms/step, " << nb * steps / wall / 1e6 << " M bond updates/s (processor time "
              << cpu / steps * 1e3 << " ms/step)\n";
    const double productFmas = pairProductFmas(model), peak = peakFmaPerSecond();
    std::cout << "floor        : pair products " << std::setprecision(3) << productFmas / 1e9 << " G FMAs a step, "
              << productFmas / peak * 1e3 << " ms/step at this core's peak of " << peak / 1e9 << " G FMA/s (a ceiling of "
              << nb / (productFmas / peak) / 1e6 << " M bond updates/s a core); the step on " << threadCounts.front()
              << " thread(s) takes " << wall / steps / (productFmas / peak) << " times it\n";
    std::size_t modelBytes = 0;
    for (const auto& a : model.arrays()) modelBytes += a.bytes;
    const auto& bonds = solver.state().bonds;
    const double stateBytes = static_cast<double>((bonds.stress.capacity() + bonds.F.capacity() + bonds.internal.capacity()) * sizeof(double) +
                                                  bonds.intact.capacity());
    std::cout << "memory       : model's arrays " << std::setprecision(4) << modelBytes / 1048576.0 << " MiB = "
              << modelBytes / nb << " bytes a bond; bond state (stress, F, internal variables, intact) "
              << stateBytes / 1048576.0 << " MiB = " << stateBytes / nb << " bytes a bond; together "
              << (modelBytes + stateBytes) / nb << " bytes a bond\n";
    for (const auto& a : model.arrays())
        if (a.bytes > 0.01 * modelBytes)
            std::cout << "    " << std::left << std::setw(24) << a.name << std::right << std::setw(8) << std::setprecision(3)
                      << a.bytes / nb << " bytes a bond\n";
    std::cout << "resident     : VmRSS " << std::setprecision(4) << procStatusBytes("VmRSS") / 1e6 << " MB (" << rssBefore / 1e6
              << " MB before the block), VmHWM " << procStatusBytes("VmHWM") / 1e6 << " MB (peak)\n";
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("pdBenchmark", [&] {
        ArgumentParser args("pdBenchmark", "bond updates per second of the pdFoam time step (slope 2D, block 3D; 1 and 2 threads)");
        args.addOption("steps", "N", "time steps timed on the slope (default 2000)");
        args.addOption("blockSteps", "N", "time steps timed on the 3D block (default 3)");
        args.addOption("blockSize", "N", "particles per edge of the 3D block (default 46: 97,336 particles)");
        args.addBoolOption("noBlock", "skip the 3D block");
        args.addBoolOption("peridigmBlock", "only Peridigm's block (20^3, dx 1 mm, delta 3.015 dx, linear elastic): start-up, "
                                            "bond updates/s, bytes a bond, resident memory (-steps: default 100; -threads: default 1)");
        args.addOption("threads", "N", "time only with N threads (default: 1 and 2)");
        args.addOption("material", "NAME", "linearElastic (default), druckerPrager or druckerPragerSoftening");
        args.parse(argc, argv);
        args.printBanner(std::cout);
        // Figures depend on the vector instructions the build targets (PERISLIDE_ARCH in CMake).
#if defined(__AVX512F__)
        std::cout << "built for   : AVX-512\n\n";
#elif defined(__AVX2__)
        std::cout << "built for   : AVX2\n\n";
#else
        std::cout << "built for   : the compiler's generic target (no AVX2)\n\n";
#endif
        materialName = args.optionOrDefault("material", "linearElastic");
        if (materialName != "linearElastic" && materialName != "druckerPrager" && materialName != "druckerPragerSoftening")
            throw Error("pdBenchmark: -material must be linearElastic, druckerPrager or druckerPragerSoftening, got '" +
                        materialName + "'");
        if (args.found("threads")) threadCounts = {static_cast<int>(args.optionInteger("threads"))};
        if (args.found("peridigmBlock")) {
            if (!args.found("threads")) threadCounts = {1};
            const int n = args.found("blockSize") ? static_cast<int>(args.optionInteger("blockSize")) : 20;
            peridigmBlock(n, args.found("steps") ? static_cast<int>(args.optionInteger("steps")) : 100);
            return 0;
        }
        const int steps = args.found("steps") ? static_cast<int>(args.optionInteger("steps")) : 2000;
        if (std::any_of(threadCounts.begin(), threadCounts.end(), [](int t) { return t > 1; })) {
            const double ns = coreToCoreRoundTripNs();
            std::cout << "core to core : " << (ns > 0 ? formatNumber(std::round(ns)) + " ns a round trip of one cache line between threads 0 and 1"
                                                      : std::string("not measured (the two threads did not run at the same time)"))
                      << "\n\n";
        }
        measure<2>("slope (2D plane strain, delta = 3 dx)", slopeCloud(), steps, 31700);
        if (!args.found("noBlock")) {
            const int n = args.found("blockSize") ? static_cast<int>(args.optionInteger("blockSize")) : 46;
            const int bs = args.found("blockSteps") ? static_cast<int>(args.optionInteger("blockSteps")) : 3;
            measure<3>("block (3D, delta = 3 dx)", blockCloud(n), bs, 0);
        }
        return 0;
    });
}
