#include "peridynamics/UniformBaseExcitation.hpp"

#include <memory>
#include <sstream>

namespace periSlide {

template <int Dim>
UniformBaseExcitation<Dim>::UniformBaseExcitation(TimeSeriesTable table, std::filesystem::path file)
    : table_(std::move(table)), file_(std::move(file))
{
}

template <int Dim> std::string UniformBaseExcitation<Dim>::describe() const
{
    std::ostringstream os;
    os << "Read " << file_.string() << ": " << table_.times().size() << " samples to t = " << table_.endTime() << " s along ("
       << table_.direction.transpose() << ") [" << table_.description << "]\n"
       << "    applied as the body force -rho a(t) (shaking in the frame of the moving base), t from the start "
          "of the shaking stage; a = 0 after t = " << table_.endTime() << " s and the run goes on to endTime";
    return os.str();
}

template class UniformBaseExcitation<2>;
template class UniformBaseExcitation<3>;

namespace {
template <int Dim> std::unique_ptr<BaseExcitation<Dim>> make(const Dictionary& d, const Case& c)
{
    std::filesystem::path file = d.getOrDefault<std::string>("file", "constant/groundMotion");
    if (file.is_relative()) file = c.root() / file;
    // The path as pdFoam always named it: <case>/constant/groundMotion.
    if (!d.found("file")) file = c.constant() / "groundMotion";
    return std::make_unique<UniformBaseExcitation<Dim>>(TimeSeriesTable::read(file), file);
}
const std::string summary = "one record a(t) along its direction (constant/groundMotion)";
const bool registered2 = BaseExcitationRegistry<2>::add("uniform", summary, make<2>);
const bool registered3 = BaseExcitationRegistry<3>::add("uniform", summary, make<3>);
} // namespace

} // namespace periSlide
