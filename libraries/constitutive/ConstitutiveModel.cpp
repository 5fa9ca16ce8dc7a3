#include "constitutive/ConstitutiveModel.hpp"

#include "constitutive/LinearElastic.hpp"
#include "core/Registry.hpp"

#include <iostream>
#include <map>

namespace periSlide {

namespace {
// The project's one name registry (core/Registry.hpp) holds the models.
using Models = Registry<ConstitutiveModel, const Dictionary&>;
} // namespace

double ConstitutiveModel::elasticEnergyDensity(const Eigen::Matrix3d& stress) const
{
    // Isotropic linear elasticity: W = p^2 / (2K) + s:s / (4G).
    const double p = stress.trace() / 3.0;
    const Eigen::Matrix3d s = stress - p * Eigen::Matrix3d::Identity();
    return p * p / (2.0 * bulkModulus()) + s.squaredNorm() / (4.0 * shearModulus());
}

void ConstitutiveModel::integrate(const Batch& batch) const
{
    // The scalar update of every bond of the batch (the lanes past count are left alone).
    static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
    for (int c = 0; c < batch.count; ++c) {
        Eigen::Matrix3d gamma, sigma;
        for (int k = 0; k < 6; ++k) {
            const bool outOfPlane = batch.planeStrain && (k == 2 || k == 4 || k == 5);
            gamma(row[k], col[k]) = gamma(col[k], row[k]) = outOfPlane ? 0.0 : batch.strainIncrement[k][c];
            sigma(row[k], col[k]) = sigma(col[k], row[k]) = outOfPlane && k != 5 ? 0.0 : batch.stress[k][c];
        }
        integrate(gamma, sigma, batch.variables(c));
        for (int k = 0; k < 6; ++k)
            if (!(batch.planeStrain && (k == 2 || k == 4))) batch.stress[k][c] = 0.5 * (sigma(row[k], col[k]) + sigma(col[k], row[k]));
    }
}

std::unique_ptr<ConstitutiveModel> ConstitutiveModel::elasticPart() const
{
    return std::make_unique<LinearElastic>(density(), youngsModulus(), poissonsRatio());
}

void ConstitutiveModelRegistry::add(const std::string& name, Factory factory) { Models::add(name, "", std::move(factory)); }

std::vector<std::string> ConstitutiveModelRegistry::names() { return Models::names(); }

std::string ConstitutiveModelRegistry::currentName(const std::string& name)
{
    // Old spelling -> name: cases written before the rename keep running.
    static const std::map<std::string, std::string> renamed{{"DruckerPrager", "druckerPrager"}};
    const auto it = renamed.find(name);
    return it == renamed.end() ? name : it->second;
}

std::unique_ptr<ConstitutiveModel> ConstitutiveModelRegistry::New(const Dictionary& dict)
{
    const std::string written = dict.get<std::string>("model");
    const std::string current = currentName(written);
    if (current != written)
        std::cerr << "warning: " << dict.valueLocation("model").str() << ": model '" << written << "' is the old spelling of '"
                  << current << "' (read as '" << current << "'; write that, the old one may go)\n";
    const std::string name = current != written ? current : dict.getWord("model", names());
    return Models::create(name, dict.valueLocation("model"), "material model", dict);
}

} // namespace periSlide
