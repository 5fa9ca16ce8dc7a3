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

/// One point-data array: a name, the values of one of the field types and their unit ("m", "Pa",
/// "-"; empty: none, as for labels).
struct PointDataArray {
    std::string name;
    std::variant<std::vector<double>, std::vector<Vector3>, std::vector<SymmTensor>, std::vector<label>> values;
    std::string unit = "";
    std::size_t size() const;
};

/// Write particles and their point data to a .vtu file (atomically). Symmetric tensors are
/// reordered to VTK's convention (XX YY ZZ XY YZ XZ) so that ParaView shows the right components;
/// vectors' components are named X Y Z, tensors' XX ... XZ. Each array's unit is its
/// vtkDataArray::UNITS_LABEL (an information key the XML file keeps), and the field data array
/// `units` lists "name [unit]" for every array that has one (ParaView's Information panel shows it).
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
