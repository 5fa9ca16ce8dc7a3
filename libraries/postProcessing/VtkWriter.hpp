#pragma once
// VTK XML output for ParaView: particles as an unstructured grid of vertex cells (.vtu, binary
// appended data) and a .pvd collection that makes the time directories a time series. Opens in
// ParaView without plugins.

#include "core/Field.hpp"

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace periSlide {

/// One point-data array: a name and the values of one of the field types.
struct PointDataArray {
    std::string name;
    std::variant<std::vector<double>, std::vector<Vector3>, std::vector<SymmTensor>, std::vector<label>> values;
    std::size_t size() const;
};

/// Write particles and their point data to a .vtu file (atomically). Symmetric tensors are
/// reordered to VTK's convention (XX YY ZZ XY YZ XZ) so that ParaView shows the right components.
/// One value for the whole grid (VTK field data), e.g. shakingStartTime.
struct FieldDataValue {
    std::string name;
    double value;
};

void writeVtu(const std::filesystem::path& path, const std::vector<Vector3>& points, const std::vector<PointDataArray>& data,
              const std::vector<FieldDataValue>& fieldData = {});

struct PvdEntry {
    double time;
    std::string file; // relative to the .pvd
};

/// Write a .pvd collection (atomically).
void writePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

} // namespace periSlide
