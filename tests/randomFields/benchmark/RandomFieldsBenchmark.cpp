// Time for one realisation of the paper's field (squared exponential, eq. 47) per generator:
//   slope : the seismic-slope particles (2D lattice dx 0.5 m, 2,121 points), Theta = (20, 4) m
//   cloud3D: 1,000,000 points (a 100 x 100 x 100 lattice, dx 1 m), Theta = (20, 20, 4) m
// MLE_exponential_circulant: the non-separable exponential model, nodal field by circulant embedding.
// "Setup" is the once-per-point-set cost (factorisation, weights), "Realisation" one field.
// Run: build/tests/bin/randomFieldsBenchmark [--benchmark_filter=slope]

#include "TestPoints.hpp"

#include "randomFields/GaussianFieldGenerator.hpp"

#include <benchmark/benchmark.h>

#include <iostream>
#include <sstream>
#include <string>

using namespace periSlide;

namespace {

const PointSet& slope()
{
    static const PointSet p = test::seismicSlopeLattice(0.5);
    return p;
}

const PointSet& cloud3D()
{
    static const PointSet p = test::boxLattice(3, {100, 100, 100}, 1.0);
    return p;
}

std::unique_ptr<GaussianFieldGenerator> make(const std::string& name, const std::string& coeffs, const PointSet& p)
{
    // "exponential:" in front of the coefficients selects the (non-separable) Markov model.
    std::string c = coeffs, modelName = "squaredExponential";
    if (c.rfind("exponential:", 0) == 0) {
        c = c.substr(12);
        modelName = "exponential";
    }
    const std::string model = "model " + modelName + (p.nDim == 2 ? "; scales (20 4);" : "; scales (20 20 4);");
    std::ostringstream log;
    return GaussianFieldGenerator::New(name, Dictionary::parse(c), CorrelationModel::New(Dictionary::parse(model), p.nDim),
                                       p, log);
}

void setup(benchmark::State& state, const std::string& name, const std::string& coeffs, const PointSet* p)
{
    for (auto _ : state) benchmark::DoNotOptimize(make(name, coeffs, *p));
    state.counters["points"] = static_cast<double>(p->size());
}

void realisation(benchmark::State& state, const std::string& name, const std::string& coeffs, const PointSet* p)
{
    const auto g = make(name, coeffs, *p);
    std::vector<double> out(p->size());
    std::uint32_t r = 0;
    for (auto _ : state) {
        g->generate(RandomStream(1, r++), out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["points"] = static_cast<double>(p->size());
}

#define SLOPE(label, gen, coeffs)                                                                                       \
    BENCHMARK_CAPTURE(setup, slope_##label, gen, coeffs, &slope())->Unit(benchmark::kMillisecond);                      \
    BENCHMARK_CAPTURE(realisation, slope_##label, gen, coeffs, &slope())->Unit(benchmark::kMillisecond)

SLOPE(MLE, "MLE", "");
SLOPE(cholesky, "cholesky", "");
SLOPE(KarhunenLoeve, "KarhunenLoeve", "");
SLOPE(spectral500, "spectral", "modes 500;");

BENCHMARK_CAPTURE(setup, cloud3D_MLE, "MLE", "", &cloud3D())->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(realisation, cloud3D_MLE, "MLE", "", &cloud3D())->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(setup, cloud3D_MLE_exponential_circulant, "MLE", "exponential:", &cloud3D())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(realisation, cloud3D_MLE_exponential_circulant, "MLE", "exponential:", &cloud3D())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(realisation, cloud3D_spectral100, "spectral", "modes 100;", &cloud3D())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

} // namespace

// Google Benchmark's main, with -help as every PeriSlide executable takes it (the library only
// knows --help, and stops at a single-dash flag as unrecognised).
int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << "Usage: randomFieldsBenchmark [--benchmark_filter=REGEX] [--benchmark_OPTION=VALUE ...]\n\n"
                         "Time for one realisation of the method paper's random field, per generator (Google Benchmark).\n\n"
                         "Options:\n"
                         "  --benchmark_filter=REGEX  only the benchmarks whose name matches, e.g. slope\n"
                         "  --benchmark_list_tests    list the benchmarks and exit\n"
                         "  --benchmark_format=F      console, json or csv\n"
                         "  -help                 print this usage and exit\n";
            return 0;
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
