#pragma once
// Base excitation `uniform`: one acceleration history a(tau) along one direction e (a table of
// class timeSeriesTable, TimeSeriesTable.hpp, as prepareGroundMotion writes it): a_b = a(tau) e.
//     baseExcitation { type uniform; file "constant/groundMotion"; }   // both keys optional

#include "core/TimeSeriesTable.hpp"
#include "peridynamics/BaseExcitation.hpp"

#include <filesystem>

namespace periSlide {

template <int Dim> class UniformBaseExcitation final : public BaseExcitation<Dim> {
public:
    using Vec = typename BaseExcitation<Dim>::Vec;
    /// The table's values along its direction; `file` only for the log.
    explicit UniformBaseExcitation(TimeSeriesTable table, std::filesystem::path file = {});
    void addFrameAcceleration(double tau, Vec& body) const override { body -= table_(tau) * table_.direction.template head<Dim>(); }
    double duration() const override { return lastNonZeroTime(table_); }
    std::string describe() const override;
    const TimeSeriesTable& table() const { return table_; }

private:
    TimeSeriesTable table_;
    std::filesystem::path file_;
};

extern template class UniformBaseExcitation<2>;
extern template class UniformBaseExcitation<3>;

} // namespace periSlide
