#pragma once
// The physical units of the fields PeriSlide writes, in one place: field files carry them in their
// header (`dimensions [kg m s K mol A cd];`, OpenFOAM's exponent vector, with the unit in a
// comment), pdToVTK in each array's metadata, the pictures in their colour bars and axis labels.
// Fields are known by name (D, U, sigma, the material's internal variables, the reference cloud's
// positions and volume, the restart state's arrays, the run-out summary's scalars); labels
// (indices, flags) have none.

#include <array>
#include <filesystem>
#include <optional>
#include <string>

namespace periSlide {

/// Exponents of kg, m, s, K, mol, A, cd (OpenFOAM's order).
struct Dimensions {
    std::array<int, 7> exponent{};
    bool operator==(const Dimensions&) const = default;
    /// "[0 1 -1 0 0 0 0]"
    std::string toString() const;
    /// The SI unit: "m", "m/s", "Pa", "kg/m^3", ...; "-" when dimensionless; else "kg^a m^b s^c ...".
    std::string symbol() const;
    /// Parse "[0 1 -1 0 0 0 0]" (7 integers; OpenFOAM's 5-entry form too); nullopt if it is not one.
    static std::optional<Dimensions> parse(const std::string& text);
};

/// What a field's numbers measure: its dimensions, and the unit they are written in (the SI unit
/// of the dimensions, except angles in degrees: "deg", dimensionless).
struct FieldQuantity {
    Dimensions dimensions;
    std::string unit;
};

/// The quantity of the field `name` (a file name of a time directory, constant/particles or
/// restart/), or nullopt for a field PeriSlide does not know.
std::optional<FieldQuantity> fieldQuantity(const std::string& name);

/// "D [m]", "sigma [Pa]", "equivalentPlasticStrain [-]"; the bare name for an unknown field. With
/// `component` ("x", "magnitude", "xy"), "D_x [m]", "|D| [m]", "sigma_xy [Pa]".
std::string labelWithUnit(const std::string& name, const std::string& component = "");

/// The unit of a field of that name whose file says `dimensions` (nullopt: the file does not, as
/// files written before PeriSlide wrote them): the name's unit where it has those dimensions (so
/// that degrees stay "deg"), the dimensions' SI symbol otherwise; "" for neither.
std::string unitOf(const std::string& name, const std::optional<Dimensions>& dimensions);

} // namespace periSlide
