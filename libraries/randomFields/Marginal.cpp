#include "randomFields/Marginal.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>

namespace periSlide {

Marginal::Marginal(Kind kind, double mean, double cov, double lower, double upper)
    : kind_(kind), mean_(mean), cov_(cov)
{
    if (!(cov >= 0)) throw Error("random field: CoV must be >= 0");
    if (kind == Kind::logNormal) {
        if (!(mean > 0)) throw Error("random field: a log-normal field needs mean > 0");
        sigma_ = std::sqrt(std::log1p(cov * cov));
        mu_ = std::log(mean) - 0.5 * sigma_ * sigma_;
    } else {
        sigma_ = cov * std::abs(mean);
        mu_ = mean;
    }
    if (!(lower < upper)) throw Error("random field: truncation needs lower < upper");
    auto standardised = [&](double x) {
        if (kind == Kind::logNormal) {
            if (x <= 0) return -std::numeric_limits<double>::infinity();
            x = std::log(x);
        }
        return sigma_ > 0 ? (x - mu_) / sigma_ : (x < mu_ ? -INFINITY : INFINITY);
    };
    if (std::isfinite(lower) || std::isfinite(upper)) {
        truncated_ = true;
        pLower_ = std::isfinite(lower) ? gsl_cdf_ugaussian_P(standardised(lower)) : 0.0;
        pUpper_ = std::isfinite(upper) ? gsl_cdf_ugaussian_P(standardised(upper)) : 1.0;
        if (!(pUpper_ > pLower_)) throw Error("random field: the truncation interval has zero probability");
    }
}

Marginal Marginal::fromDictionary(const Dictionary& dict)
{
    const std::string d = dict.getWord("distribution", {"normal", "logNormal"});
    const double mean = dict.get<double>("mean");
    const double cov = dict.get<double>("CoV", Range::nonNegative());
    if (d == "logNormal" && !(mean > 0)) throw InputError(dict.entry("mean").where, "a log-normal field needs mean > 0");
    double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
    if (dict.found("truncation")) {
        const Dictionary& t = dict.subDict("truncation");
        lower = t.getOrDefault<double>("lower", lower);
        upper = t.getOrDefault<double>("upper", upper);
        if (!(lower < upper)) throw InputError(t.where(), "truncation: lower must be < upper");
    }
    return Marginal(d == "normal" ? Kind::normal : Kind::logNormal, mean, cov, lower, upper);
}

double Marginal::operator()(double g) const
{
    if (truncated_) {
        // Map g to the same quantile of the truncated distribution (clamped off 0 and 1).
        double p = pLower_ + gsl_cdf_ugaussian_P(g) * (pUpper_ - pLower_);
        p = std::clamp(p, 1e-300, 1.0 - 1e-16);
        g = gsl_cdf_ugaussian_Pinv(p);
    }
    const double y = mu_ + sigma_ * g;
    return kind_ == Kind::logNormal ? std::exp(y) : y;
}

} // namespace periSlide
