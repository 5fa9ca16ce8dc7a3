// Base excitation `components`: several acceleration histories, each along its own direction (two
// horizontal components, or a horizontal and a vertical one), a_b(tau) = sum_k a_k(tau) e_k. Each
// file is a table of class timeSeriesTable with its direction, as prepareGroundMotion writes it
// (run it once per component with its `direction`, e.g. into constant/groundMotionX and ...Y).
//     baseExcitation { type components; files ("constant/groundMotionX" "constant/groundMotionY"); }

#include "core/TimeSeriesTable.hpp"
#include "peridynamics/BaseExcitation.hpp"

#include <algorithm>
#include <memory>
#include <sstream>
#include <vector>

namespace periSlide {

namespace {
template <int Dim> class ComponentsBaseExcitation final : public BaseExcitation<Dim> {
public:
    using Vec = typename BaseExcitation<Dim>::Vec;
    ComponentsBaseExcitation(const Dictionary& d, const Case& c)
    {
        const auto names = d.get<std::vector<std::string>>("files");
        if (names.empty()) throw InputError(d.entry("files").where, "files: give at least one table (one per component)");
        for (const auto& name : names) {
            std::filesystem::path file = name;
            if (file.is_relative()) file = c.root() / file;
            tables_.push_back(TimeSeriesTable::read(file));
            files_.push_back(file);
            if (tables_.back().direction.template tail<3 - Dim>().norm() != 0)
                throw InputError(d.entry("files").where, file.string() + ": its direction (" +
                                                             formatNumber(tables_.back().direction.x()) + " " +
                                                             formatNumber(tables_.back().direction.y()) + " " +
                                                             formatNumber(tables_.back().direction.z()) + ") leaves the " +
                                                             std::to_string(Dim) + "D plane of the case");
        }
    }
    void addFrameAcceleration(double tau, Vec& body) const override
    {
        for (const auto& t : tables_) body -= t(tau) * t.direction.template head<Dim>();
    }
    double duration() const override
    {
        double d = 0;
        for (const auto& t : tables_) d = std::max(d, lastNonZeroTime(t));
        return d;
    }
    std::string describe() const override
    {
        std::ostringstream os;
        for (std::size_t k = 0; k < tables_.size(); ++k) {
            const auto& t = tables_[k];
            os << "Read " << files_[k].string() << ": " << t.times().size() << " samples to t = " << t.endTime() << " s along ("
               << t.direction.transpose() << ") [" << t.description << "]\n";
        }
        os << "    the sum of the " << tables_.size()
           << " components applied as the body force -rho a(t) (shaking in the frame of the moving base), t from the start of "
              "the shaking stage; each component 0 after its last time";
        return os.str();
    }

private:
    std::vector<TimeSeriesTable> tables_;
    std::vector<std::filesystem::path> files_;
};

template <int Dim> std::unique_ptr<BaseExcitation<Dim>> make(const Dictionary& d, const Case& c)
{
    return std::make_unique<ComponentsBaseExcitation<Dim>>(d, c);
}
const std::string summary = "the sum of several records, each along its own direction (files)";
const bool registered2 = BaseExcitationRegistry<2>::add("components", summary, make<2>);
const bool registered3 = BaseExcitationRegistry<3>::add("components", summary, make<3>);
} // namespace

} // namespace periSlide
