#include "peridynamics/BaseExcitation.hpp"

#include <algorithm>

namespace periSlide {

template class Registry<BaseExcitation<2>, const Dictionary&, const Case&>;
template class Registry<BaseExcitation<3>, const Dictionary&, const Case&>;

template <int Dim> std::unique_ptr<BaseExcitation<Dim>> readBaseExcitation(const Dictionary& controlDict, const Case& c)
{
    if (!controlDict.found("baseExcitation"))
        return BaseExcitationRegistry<Dim>::create("uniform", controlDict.where(), "base excitation", Dictionary(), c);
    const Dictionary& d = controlDict.subDict("baseExcitation");
    const std::string type = d.get<std::string>("type");
    auto excitation = BaseExcitationRegistry<Dim>::create(type, d.entry("type").where, "base excitation type", d, c);
    d.checkAllKeysUsed("pdFoam baseExcitation");
    return excitation;
}

double lastNonZeroTime(const TimeSeriesTable& table)
{
    const auto& values = table.values();
    const auto& times = table.times();
    std::size_t last = values.size();
    while (last > 0 && values[last - 1] == 0.0) --last;
    return last == 0 ? 0.0 : times[std::min(last, times.size() - 1)];
}

template std::unique_ptr<BaseExcitation<2>> readBaseExcitation<2>(const Dictionary&, const Case&);
template std::unique_ptr<BaseExcitation<3>> readBaseExcitation<3>(const Dictionary&, const Case&);

} // namespace periSlide
