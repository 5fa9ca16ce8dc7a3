#include "peridynamics/BoundaryConditions.hpp"

#include <sstream>

namespace periSlide {

template <int Dim> BoundaryConditions<Dim>::BoundaryConditions(const Dictionary& dict, const ParticleCloud& cloud)
{
    for (const auto& name : dict.subDictKeys()) {
        const Dictionary& d = dict.subDict(name);
        const std::string setName = d.get<std::string>("set");
        if (!cloud.sets.count(setName)) {
            std::string there;
            for (const auto& [s, v] : cloud.sets) there += " " + s;
            throw InputError(d.entry("set").where, "no particle set '" + setName + "' in constant/particles (sets:" + there + ")");
        }
        const auto& particles = cloud.set(setName);
        const std::string type = d.get<std::string>("type");
        const auto condition = BoundaryConditionRegistry<Dim>::create(type, d.entry("type").where, "boundary condition type", d);
        add(particles, *condition);
        std::ostringstream os;
        os << name << ": " << type << " on set " << setName << " (" << particles.size() << " particles)" << condition->detail();
        descriptions_.push_back(os.str());
    }
}

template <int Dim> void BoundaryConditions<Dim>::add(const std::vector<label>& particles, const Mat& P, const Vec& v0)
{
    for (label p : particles) {
        if (static_cast<std::size_t>(p) >= index_.size()) index_.resize(p + 1, -1);
        if (index_[p] < 0) {
            index_[p] = static_cast<long>(constraints_.size());
            constraints_.push_back({p, P, v0});
        } else {
            auto& c = constraints_[index_[p]];
            c.P = P * c.P;
            c.v0 = P * c.v0 + v0;
        }
    }
}

template <int Dim> void BoundaryConditions<Dim>::add(const std::vector<label>& particles, const BoundaryCondition<Dim>& condition)
{
    add(particles, condition.projector(), condition.prescribedVelocity());
}

template <int Dim> void BoundaryConditions<Dim>::addFixed(const std::vector<label>& particles)
{
    add(particles, Mat::Zero(), Vec::Zero());
}
template <int Dim> void BoundaryConditions<Dim>::addRoller(const std::vector<label>& particles, const Vec& n)
{
    add(particles, Mat::Identity() - n * n.transpose(), Vec::Zero());
}
template <int Dim> void BoundaryConditions<Dim>::addVelocity(const std::vector<label>& particles, const Vec& value)
{
    add(particles, Mat::Zero(), value);
}

template class Registry<BoundaryCondition<2>, const Dictionary&>;
template class Registry<BoundaryCondition<3>, const Dictionary&>;
template class BoundaryConditions<2>;
template class BoundaryConditions<3>;

} // namespace periSlide
