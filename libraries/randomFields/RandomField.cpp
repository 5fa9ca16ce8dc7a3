#include "randomFields/RandomField.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

RandomField::RandomField(const Dictionary& dict, const PointSet& points, std::ostream& log)
    : model_(CorrelationModel::New(dict.subDict("correlation"), points.nDim)), marginal_(Marginal::fromDictionary(dict))
{
    const std::string name = dict.getWordOrDefault("generator", "MLE", GaussianFieldGenerator::names());
    // Coefficients of the generators not chosen may stay in the file (switching is one word).
    for (const auto& n : GaussianFieldGenerator::names())
        if (n != name && dict.found(n + "Coeffs")) {
            dict.markUsed(n + "Coeffs");
            if (dict.isDictionary(n + "Coeffs")) dict.subDict(n + "Coeffs").markAllUsed();
        }
    const Dictionary empty(dict.name() + "/" + name + "Coeffs");
    const Dictionary& coeffs = dict.found(name + "Coeffs") ? dict.subDict(name + "Coeffs") : empty;
    log << "random field: " << marginal_.kindName() << ", mean " << marginal_.mean() << ", CoV " << marginal_.cov()
        << (marginal_.truncated() ? " (truncated)" : "") << "; correlation " << model_->describe() << "; generator "
        << name << " at " << points.size() << " points" << std::endl;
    generator_ = GaussianFieldGenerator::New(name, coeffs, model_, points, log);
}

RandomField::RandomField(std::shared_ptr<const CorrelationModel> model, std::unique_ptr<GaussianFieldGenerator> generator,
                         Marginal marginal)
    : model_(std::move(model)), generator_(std::move(generator)), marginal_(marginal)
{
}

std::vector<double> RandomField::realise(const RandomStream& random) const
{
    std::vector<double> v = generator_->generate(random);
    for (double& x : v) x = marginal_(x);
    return v;
}

std::pair<std::vector<double>, std::vector<double>> crossCorrelatedPair(const GaussianFieldGenerator& g,
                                                                        const RandomStream& random, double r)
{
    if (!(r >= -1 && r <= 1)) throw Error("cross-correlation must be in [-1, 1]");
    std::vector<double> z1 = g.generate(random.forField(0));
    std::vector<double> z2 = g.generate(random.forField(1));
    const double c = std::sqrt(1 - r * r);
    for (std::size_t i = 0; i < z2.size(); ++i) z2[i] = r * z1[i] + c * z2[i];
    return {std::move(z1), std::move(z2)};
}

FieldStatistics fieldStatistics(std::span<const double> values)
{
    FieldStatistics s;
    s.n = values.size();
    if (s.n == 0) return s;
    double sum = 0;
    s.min = s.max = values[0];
    for (double x : values) {
        sum += x;
        s.min = std::min(s.min, x);
        s.max = std::max(s.max, x);
    }
    s.mean = sum / s.n;
    double ss = 0;
    for (double x : values) ss += (x - s.mean) * (x - s.mean);
    s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
    s.cov = s.mean != 0 ? s.sd / std::abs(s.mean) : 0.0;
    return s;
}

} // namespace periSlide
