#include "postProcessing/VtkWriter.hpp"

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationStringKey.h>
#include <vtkStringArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <iomanip>
#include <sstream>

namespace periSlide {

std::size_t PointDataArray::size() const
{
    return std::visit([](const auto& v) { return v.size(); }, values);
}

namespace {

template <class T> vtkSmartPointer<vtkAbstractArray> toVtkArray(const std::string& name, const std::vector<T>& values);

vtkSmartPointer<vtkAbstractArray> toVtkArray(const PointDataArray& array)
{
    auto a = std::visit([&](const auto& v) { return toVtkArray(array.name, v); }, array.values);
    if (!array.unit.empty()) a->GetInformation()->Set(vtkDataArray::UNITS_LABEL(), array.unit.c_str());
    return a;
}

template <class T> vtkSmartPointer<vtkAbstractArray> toVtkArray(const std::string& name, const std::vector<T>& values)
{
    if constexpr (std::is_same_v<T, label>) {
        auto a = vtkSmartPointer<vtkTypeInt64Array>::New();
        a->SetName(name.c_str());
        a->SetNumberOfComponents(1);
        a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
        return a;
    } else {
        auto a = vtkSmartPointer<vtkDoubleArray>::New();
        a->SetName(name.c_str());
        const vtkIdType n = static_cast<vtkIdType>(values.size());
        if constexpr (std::is_same_v<T, double>) {
            a->SetNumberOfComponents(1);
            a->SetNumberOfTuples(n);
            for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, values[i]);
        } else if constexpr (std::is_same_v<T, Vector3>) {
            a->SetNumberOfComponents(3);
            a->SetNumberOfTuples(n);
            static const char* names[3] = {"X", "Y", "Z"};
            for (int c = 0; c < 3; ++c) a->SetComponentName(c, names[c]);
            for (vtkIdType i = 0; i < n; ++i) a->SetTuple3(i, values[i][0], values[i][1], values[i][2]);
        } else {
            // OpenFOAM order xx xy xz yy yz zz -> VTK's symmetric tensor order XX YY ZZ XY YZ XZ.
            a->SetNumberOfComponents(6);
            a->SetNumberOfTuples(n);
            static constexpr int fromFoam[6] = {0, 3, 5, 1, 4, 2};
            static const char* names[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
            for (int c = 0; c < 6; ++c) a->SetComponentName(c, names[c]);
            for (vtkIdType i = 0; i < n; ++i) {
                double t[6];
                for (int c = 0; c < 6; ++c) t[c] = values[static_cast<std::size_t>(i)].component[fromFoam[c]];
                a->SetTuple(i, t);
            }
        }
        return a;
    }
}

} // namespace

void writeVtu(const std::filesystem::path& path, const std::vector<Vector3>& points, const std::vector<PointDataArray>& data,
              const std::vector<FieldDataValue>& fieldData)
{
    const vtkIdType n = static_cast<vtkIdType>(points.size());
    vtkNew<vtkPoints> vtkPts;
    vtkPts->SetDataTypeToDouble();
    vtkPts->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) vtkPts->SetPoint(i, points[i].data());

    // One vertex cell per particle, so ParaView renders them without a Glyph filter.
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(vtkPts);
    grid->SetCells(VTK_VERTEX, cells);
    for (const auto& array : data) {
        if (array.size() != points.size())
            throw Error("VTK output: the field '" + array.name + "' has " + std::to_string(array.size()) + " values for " +
                        std::to_string(points.size()) + " particles");
        grid->GetPointData()->AddArray(toVtkArray(array));
    }
    vtkNew<vtkStringArray> units;
    units->SetName("units");
    for (const auto& array : data)
        if (!array.unit.empty()) units->InsertNextValue(array.name + " [" + array.unit + "]");
    if (units->GetNumberOfValues() > 0) grid->GetFieldData()->AddArray(units);

    for (const auto& value : fieldData) {
        vtkNew<vtkDoubleArray> array;
        array->SetName(value.name.c_str());
        array->InsertNextValue(value.value);
        grid->GetFieldData()->AddArray(array);
    }

    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff(); // raw binary appended data
    writer->SetHeaderTypeToUInt64(); // large clouds (3D) exceed 4 GiB arrays' 32-bit headers
    writer->WriteToOutputStringOn();
    if (!writer->Write()) throw IOError(path.string(), "VTK could not encode the grid");
    const std::string bytes = writer->GetOutputString();
    writeFileAtomically(path, [&](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void writePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries)
{
    writeFileAtomically(path, [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n";
        for (const auto& e : entries)
            os << "    <DataSet timestep=\"" << formatNumber(e.time) << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
        os << "  </Collection>\n</VTKFile>\n";
    });
}

} // namespace periSlide
