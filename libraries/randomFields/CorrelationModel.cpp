#include "randomFields/CorrelationModel.hpp"

#include "core/Registry.hpp"

#include "randomFields/RandomStream.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace periSlide {

Eigen::Matrix3d Anisotropy::axes() const
{
    const double a = rotationDegrees * std::numbers::pi / 180.0;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r(0, 0) = std::cos(a);
    r(1, 0) = std::sin(a);
    r(0, 1) = -std::sin(a);
    r(1, 1) = std::cos(a);
    return r;
}

CorrelationModel::CorrelationModel(Anisotropy a) : anisotropy_(std::move(a))
{
    Eigen::Matrix3d inverseScales = Eigen::Matrix3d::Zero();
    for (int i = 0; i < anisotropy_.nDim; ++i) inverseScales(i, i) = 1.0 / anisotropy_.scales[i];
    toScaled_ = inverseScales * anisotropy_.axes().transpose();
}

Vector3 CorrelationModel::toScaled(const Vector3& lag) const { return toScaled_ * lag; }

Vector3 CorrelationModel::fromScaledWaveVector(const Vector3& kScaled) const
{
    // k . lag = kScaled . (T lag) = (T^T kScaled) . lag
    return toScaled_.transpose() * kScaled;
}

std::string CorrelationModel::describe() const
{
    std::ostringstream os;
    os << name() << " scales (";
    for (int i = 0; i < nDim(); ++i) os << (i ? " " : "") << anisotropy_.scales[i];
    os << ")";
    if (anisotropy_.rotated()) os << " rotation " << anisotropy_.rotationDegrees << " deg";
    return os.str();
}

namespace {
using CorrelationModels = Registry<CorrelationModel, const Dictionary&, const Anisotropy&>;
} // namespace

CorrelationModel::Registration::Registration(const std::string& name, Factory f) { CorrelationModels::add(name, "", std::move(f)); }

std::unique_ptr<CorrelationModel> CorrelationModel::New(const Dictionary& dict, int nDim)
{
    if (nDim != 2 && nDim != 3) throw Error("random fields need nDim 2 or 3, not " + std::to_string(nDim));
    const std::string model = dict.getWord("model", CorrelationModels::names());

    Anisotropy a;
    a.nDim = nDim;
    const auto scales = dict.get<std::vector<double>>("scales");
    const auto& where = dict.entry("scales").where;
    if (static_cast<int>(scales.size()) < nDim || scales.size() > 3)
        throw InputError(where, "scales: expected " + std::to_string(nDim) +
                                    " scales of fluctuation (Theta_x Theta_y" + (nDim == 3 ? " Theta_z" : "") +
                                    ") in metres, got " + std::to_string(scales.size()));
    for (int i = 0; i < nDim; ++i) {
        if (!(scales[i] > 0)) throw InputError(where, "scales: every scale of fluctuation must be > 0");
        a.scales[i] = scales[i];
    }
    a.rotationDegrees = dict.getOrDefault<double>("rotation", 0.0, Range::inRange(-360, 360).meaning("(degrees)"));
    return CorrelationModels::create(model, dict.valueLocation("model"), "correlation model", dict, a);
}

Vector3 normalVector(SequentialRandom& random, int nDim)
{
    Vector3 z = Vector3::Zero();
    for (int i = 0; i < nDim; ++i) z[i] = random.normal();
    return z;
}

} // namespace periSlide
