#include "core/TimeSeriesTable.hpp"

#include "core/AtomicFile.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace periSlide {

TimeSeriesTable::TimeSeriesTable(std::vector<double> times, std::vector<double> values)
    : times_(std::move(times)), values_(std::move(values))
{
    if (times_.size() != values_.size())
        throw Error("time series: " + std::to_string(times_.size()) + " times but " + std::to_string(values_.size()) + " values");
    // Every row finite: the ordering check below compares neighbours only, so that a NaN in a
    // table of one row, or a NaN value, would pass it.
    for (std::size_t i = 0; i < times_.size(); ++i)
        if (!std::isfinite(times_[i]) || !std::isfinite(values_[i]))
            throw Error("time series: row " + std::to_string(i) + " (t = " + formatNumber(times_[i]) + ", value " +
                        formatNumber(values_[i]) + ") is not finite");
    for (std::size_t i = 1; i < times_.size(); ++i)
        if (!(times_[i] > times_[i - 1]))
            throw Error("time series: times must increase strictly; row " + std::to_string(i) + " has t = " +
                        std::to_string(times_[i]) + " after " + std::to_string(times_[i - 1]));
}

double TimeSeriesTable::operator()(double t) const
{
    if (times_.empty() || t < times_.front() || t > times_.back()) return 0.0;
    if (times_.size() == 1) return values_.front();
    std::size_t i = hint_;
    if (i + 1 >= times_.size() || t < times_[i] || t > times_[i + 1]) {
        auto it = std::upper_bound(times_.begin(), times_.end(), t);
        i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - times_.begin()) - 1));
        if (i + 1 >= times_.size()) i = times_.size() - 2;
        hint_ = i;
    }
    const double w = (t - times_[i]) / (times_[i + 1] - times_[i]);
    return (1.0 - w) * values_[i] + w * values_[i + 1];
}

void TimeSeriesTable::write(const std::filesystem::path& path, int precision) const
{
    FoamFileHeader h;
    h.className = "timeSeriesTable";
    h.object = path.filename().string();
    writeFileAtomically(path, [&](std::ostream& os) {
        writeFoamFileHeader(os, h);
        os << std::setprecision(precision);
        os << "direction       (" << direction[0] << ' ' << direction[1] << ' ' << direction[2] << ");\n";
        os << "units           \"" << units << "\";\n";
        Dictionary d;
        d.set("description", Value::string(description));
        d.write(os);
        os << "values\n" << times_.size() << "\n(\n";
        for (std::size_t i = 0; i < times_.size(); ++i) os << '(' << times_[i] << ' ' << values_[i] << ")\n";
        os << ");\n";
    });
}

TimeSeriesTable TimeSeriesTable::read(const std::filesystem::path& path)
{
    Dictionary d = readDictionaryFile(path, "timeSeriesTable");
    std::vector<double> t, a;
    const Entry& e = d.entry("values");
    const auto& rows = detail::listItems(detail::singleValue(d, e), "keyword 'values' in '" + d.name() + "'");
    t.reserve(rows.size());
    a.reserve(rows.size());
    for (const Value& row : rows) {
        auto pair = ValueConverter<Eigen::Vector2d>::from(row, "a row (t value) of 'values' in '" + d.name() + "'");
        t.push_back(pair[0]);
        a.push_back(pair[1]);
    }
    TimeSeriesTable table;
    try {
        table = TimeSeriesTable(std::move(t), std::move(a));
    } catch (const Error& err) {
        throw InputError(e.where, err.what());
    }
    table.direction = d.getOrDefault<Vector3>("direction", Vector3::UnitX());
    // Written so that a NaN fails it too (NaN compares false with everything).
    if (!(std::abs(table.direction.norm() - 1.0) <= 1e-6))
        throw InputError(d.valueLocation("direction"), "keyword 'direction' in '" + d.name() + "' must be a unit vector, not (" +
                                                           formatNumber(table.direction.x()) + " " + formatNumber(table.direction.y()) +
                                                           " " + formatNumber(table.direction.z()) + ")");
    table.units = d.getOrDefault<std::string>("units", "m/s^2");
    if (table.units != "m/s^2") throw InputError(d.entry("units").where, "units must be \"m/s^2\" in the solver's table");
    table.description = d.getOrDefault<std::string>("description", "");
    d.checkAllKeysUsed("the ground-motion table reader");
    return table;
}

} // namespace periSlide
