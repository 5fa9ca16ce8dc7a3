#pragma once
// Per-particle fields on disk: a FoamFile header, then `N ( values )`, as OpenFOAM's lagrangian
// fields. Four types: scalarField (double), vectorField (3 components; 2D cases write z = 0, as
// OpenFOAM does), symmTensorField (xx xy xz yy yz zz) and labelField (64-bit integers).
// Ascii writes `writePrecision` significant digits; binary writes the raw little-endian bytes
// between the parentheses and round-trips bit for bit.

#include "core/FieldUnits.hpp"
#include "core/FoamFile.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace periSlide {

using label = std::int64_t;
using Vector3 = Eigen::Vector3d;

/// A symmetric tensor in OpenFOAM component order: xx xy xz yy yz zz.
struct SymmTensor {
    std::array<double, 6> component{};
    bool operator==(const SymmTensor& o) const { return component == o.component; }
};

template <class T> struct FieldTraits;
template <> struct FieldTraits<double> {
    static constexpr const char* className = "scalarField";
    static constexpr int nComponents = 1;
};
template <> struct FieldTraits<label> {
    static constexpr const char* className = "labelField";
    static constexpr int nComponents = 1;
};
template <> struct FieldTraits<Vector3> {
    static constexpr const char* className = "vectorField";
    static constexpr int nComponents = 3;
};
template <> struct FieldTraits<SymmTensor> {
    static constexpr const char* className = "symmTensorField";
    static constexpr int nComponents = 6;
};

struct FieldWriteOptions {
    WriteFormat format = WriteFormat::ascii;
    int precision = 6;       // significant digits in ascii
    std::string location;    // written in the header, e.g. "0.6"
    // The header's `dimensions`: by default those of the file's name (core/FieldUnits), none for
    // an unknown name and for labels.
    std::optional<FieldQuantity> quantity = std::nullopt;
};

/// Write a field file atomically.
template <class T>
void writeField(const std::filesystem::path& path, const std::vector<T>& values, const FieldWriteOptions& options = {});

/// Read a field file; the FoamFile class must match T. Errors name the file and line.
template <class T> std::vector<T> readField(const std::filesystem::path& path);

/// The FoamFile class of a field file ("scalarField", ...), read from its header only.
std::string fieldClass(const std::filesystem::path& path);

/// The `dimensions` of a field file's header; nullopt where it has none (files written before
/// PeriSlide wrote them, labels). A `dimensions` that is not 7 integers is an InputError.
std::optional<Dimensions> fieldDimensions(const std::filesystem::path& path);

} // namespace periSlide
