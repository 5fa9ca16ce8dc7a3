#include "core/FieldUnits.hpp"

#include <map>
#include <sstream>

namespace periSlide {

namespace {

constexpr Dimensions none{};
constexpr Dimensions length{{0, 1, 0, 0, 0, 0, 0}};
constexpr Dimensions velocity{{0, 1, -1, 0, 0, 0, 0}};
constexpr Dimensions acceleration{{0, 1, -2, 0, 0, 0, 0}};
constexpr Dimensions pressure{{1, -1, -2, 0, 0, 0, 0}};
constexpr Dimensions volume{{0, 3, 0, 0, 0, 0, 0}};
constexpr Dimensions density{{1, -3, 0, 0, 0, 0, 0}};

const std::map<std::string, FieldQuantity>& quantities()
{
    static const std::map<std::string, FieldQuantity> table{
        // Time directories (pdFoam) and 0/ (setCohesionField, per-particle material properties).
        {"D", {length, "m"}},
        {"U", {velocity, "m/s"}},
        {"sigma", {pressure, "Pa"}},
        {"damage", {none, "-"}},
        {"equivalentPlasticStrain", {none, "-"}},
        {"cohesion", {pressure, "Pa"}},
        {"initialCohesion", {pressure, "Pa"}},
        {"residualCohesion", {pressure, "Pa"}},
        {"frictionAngle", {none, "deg"}},
        {"initialFrictionAngle", {none, "deg"}},
        {"residualFrictionAngle", {none, "deg"}},
        {"dilationAngle", {none, "deg"}},
        {"initialDilationAngle", {none, "deg"}},
        {"residualDilationAngle", {none, "deg"}},
        {"E", {pressure, "Pa"}},
        {"nu", {none, "-"}},
        {"rho", {density, "kg/m^3"}},
        // constant/particles (2D: volume per unit thickness, m^3 per m of depth all the same).
        {"positions", {length, "m"}},
        {"volume", {volume, "m^3"}},
        // postProcessing/runout/runoutSummary: the scalars of study members and their figures.
        {"finalRunout", {length, "m"}},
        {"peakRunout", {length, "m"}},
        {"finalMaxHorizontalDisplacement", {length, "m"}},
        {"finalTime", {{{0, 0, 1, 0, 0, 0, 0}}, "s"}},
        {"peakTime", {{{0, 0, 1, 0, 0, 0, 0}}, "s"}},
        {"wallTime", {{{0, 0, 1, 0, 0, 0, 0}}, "s"}},
        // restart/
        {"x", {length, "m"}},
        {"origin", {length, "m"}},
        {"v", {velocity, "m/s"}},
        {"a", {acceleration, "m/s^2"}},
        {"bondStress", {pressure, "Pa"}},
        {"contactDistance", {length, "m"}},
    };
    return table;
}

} // namespace

std::string Dimensions::toString() const
{
    std::string s = "[";
    for (std::size_t i = 0; i < exponent.size(); ++i) s += (i ? " " : "") + std::to_string(exponent[i]);
    return s + "]";
}

std::string Dimensions::symbol() const
{
    static const std::pair<Dimensions, const char*> named[] = {
        {none, "-"},         {length, "m"},      {velocity, "m/s"}, {acceleration, "m/s^2"}, {pressure, "Pa"},
        {volume, "m^3"},     {density, "kg/m^3"}, {{{0, 2, 0, 0, 0, 0, 0}}, "m^2"}, {{{0, 0, 1, 0, 0, 0, 0}}, "s"},
        {{{1, 0, 0, 0, 0, 0, 0}}, "kg"}, {{{1, 1, -2, 0, 0, 0, 0}}, "N"}, {{{1, 2, -2, 0, 0, 0, 0}}, "J"},
    };
    for (const auto& [d, s] : named)
        if (d == *this) return s;
    static const char* base[7] = {"kg", "m", "s", "K", "mol", "A", "cd"};
    std::string s;
    for (int i = 0; i < 7; ++i) {
        if (exponent[i] == 0) continue;
        if (!s.empty()) s += ' ';
        s += base[i];
        if (exponent[i] != 1) s += '^' + std::to_string(exponent[i]);
    }
    return s;
}

std::optional<Dimensions> Dimensions::parse(const std::string& text)
{
    std::string t = text;
    const auto open = t.find('['), close = t.rfind(']');
    if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
    std::istringstream is(t.substr(open + 1, close - open - 1));
    Dimensions d;
    int n = 0, x = 0;
    while (is >> x) {
        if (n == 7) return std::nullopt;
        d.exponent[static_cast<std::size_t>(n++)] = x;
    }
    if (!is.eof() || (n != 7 && n != 5)) return std::nullopt;
    return d;
}

std::optional<FieldQuantity> fieldQuantity(const std::string& name)
{
    const auto& table = quantities();
    const auto it = table.find(name);
    if (it == table.end()) return std::nullopt;
    return it->second;
}

std::string labelWithUnit(const std::string& name, const std::string& component)
{
    std::string label = name;
    if (component == "magnitude") label = "|" + name + "|";
    else if (!component.empty()) label = name + "_" + component;
    const auto q = fieldQuantity(name);
    return q ? label + " [" + q->unit + "]" : label;
}

std::string unitOf(const std::string& name, const std::optional<Dimensions>& dimensions)
{
    const auto q = fieldQuantity(name);
    if (!dimensions) return q ? q->unit : "";
    if (q && q->dimensions == *dimensions) return q->unit;
    return dimensions->symbol();
}

} // namespace periSlide
