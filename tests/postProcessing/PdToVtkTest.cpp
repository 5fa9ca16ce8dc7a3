// pdToVTK: the written files, read back with VTK's own XML reader, hold the same points (reference
// + D) and the same field values; symmetric tensors land in VTK's component order; the arrays
// carry their units and component names, and the t = 0 frame D and U (zero).

#include "particles/ParticleGenerator.hpp"
#include "postProcessing/ParticleFieldsToVtk.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationStringKey.h>
#include <vtkStringArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace periSlide;

namespace {

struct ExportedCase {
    test::TemporaryDirectory dir;
    std::filesystem::path root;
    ParticleCloud cloud;
    std::vector<Vector3> D;
    std::vector<SymmTensor> sigma;
    std::vector<double> damage;

    explicit ExportedCase(const std::string& format)
    {
        root = dir.path() / "slopeCase";
        dir.write("slopeCase/system/controlDict", "writeFormat " + format + "; writePrecision 17;");
        auto d = Dictionary::parse("dx 0.5; regions { s { type polygon; vertices ((0 0) (6 0) (4 2) (0 2)); } }"
                                   "sets { base { type box; min (0 0); max (6 0.5); } }",
                                   "blockParticlesDict");
        cloud = generateParticles(d);
        Case c(root);
        writeParticleCloud(c, cloud);
        const auto out = c.outputSettings();
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            D.emplace_back(0.01 * i, -0.002 * i, 0.0);
            SymmTensor s;
            s.component = {-1.0 * i, 2.0, 3.0, -4.0 * i, 5.0, 6.0}; // xx xy xz yy yz zz
            sigma.push_back(s);
            damage.push_back(i % 3 == 0 ? 0.25 : 0.0);
        }
        writeField(root / "0.6" / "D", D, out.fieldOptions("0.6"));
        writeField(root / "0.6" / "sigma", sigma, out.fieldOptions("0.6"));
        writeField(root / "0.6" / "damage", damage, out.fieldOptions("0.6"));
        writeField(root / "0.6" / "notParticles", std::vector<double>{1, 2, 3}, out.fieldOptions("0.6"));
        dir.write("slopeCase/0.6/restart/state", "ignored: a sub-folder");
        dir.write("slopeCase/0.6/README", "not a field file");
        writeField(root / "0" / "cohesion", std::vector<double>(cloud.size(), 5000.0), out.fieldOptions("0"));

        VtkExportOptions options;
        options.times = listTimeDirectories(root);
        std::ostringstream log;
        exportCaseToVtk(c, cloud, options, log);
        logText = log.str();
    }
    std::string logText;
};

/// A rectangular cloud of lx x ly metres at dx = 1 written to <dir>/<name>, ascii: the case of the
/// tests that make their own time directories.
ParticleCloud writeSmallCase(test::TemporaryDirectory& dir, const std::string& name, double lx, double ly)
{
    dir.write(name + "/system/controlDict", "writeFormat ascii;");
    std::ostringstream vertices;
    vertices << "((0 0) (" << lx << " 0) (" << lx << ' ' << ly << ") (0 " << ly << "))";
    auto d = Dictionary::parse("dx 1; regions { s { type polygon; vertices " + vertices.str() + "; } }", "blockParticlesDict");
    ParticleCloud cloud = generateParticles(d);
    writeParticleCloud(Case(dir.path() / name), cloud);
    return cloud;
}

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const std::filesystem::path& p)
{
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(p.c_str());
    reader->Update();
    vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
    return grid;
}

} // namespace

class PdToVtk : public ::testing::TestWithParam<std::string> {};

TEST_P(PdToVtk, FilesReadBackWithTheSamePointsAndValues)
{
    ExportedCase ex(GetParam());
    const auto vtkDir = ex.root / "VTK";
    ASSERT_TRUE(std::filesystem::exists(vtkDir / "slopeCase_reference.vtu")) << ex.logText;
    ASSERT_TRUE(std::filesystem::exists(vtkDir / "slopeCase_0.6.vtu")) << ex.logText;
    ASSERT_TRUE(std::filesystem::exists(vtkDir / "slopeCase_0.vtu")) << ex.logText;

    auto grid = readVtu(vtkDir / "slopeCase_0.6.vtu");
    ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(ex.cloud.size()));
    ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(ex.cloud.size()));
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
        double p[3];
        grid->GetPoint(i, p);
        Vector3 expected = ex.cloud.positions[i] + ex.D[i]; // current positions
        for (int k = 0; k < 3; ++k) EXPECT_EQ(p[k], expected[k]) << i;
    }
    auto* damage = grid->GetPointData()->GetArray("damage");
    ASSERT_NE(damage, nullptr);
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) EXPECT_EQ(damage->GetTuple1(i), ex.damage[i]);

    auto* sigma = grid->GetPointData()->GetArray("sigma");
    ASSERT_NE(sigma, nullptr);
    ASSERT_EQ(sigma->GetNumberOfComponents(), 6);
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
        const auto& s = ex.sigma[i].component;
        // VTK order: XX YY ZZ XY YZ XZ.
        EXPECT_EQ(sigma->GetComponent(i, 0), s[0]);
        EXPECT_EQ(sigma->GetComponent(i, 1), s[3]);
        EXPECT_EQ(sigma->GetComponent(i, 2), s[5]);
        EXPECT_EQ(sigma->GetComponent(i, 3), s[1]);
        EXPECT_EQ(sigma->GetComponent(i, 4), s[4]);
        EXPECT_EQ(sigma->GetComponent(i, 5), s[2]);
    }
    auto* D = grid->GetPointData()->GetArray("D");
    ASSERT_NE(D, nullptr);
    EXPECT_EQ(D->GetComponent(7, 0), ex.D[7][0]);
    EXPECT_EQ(grid->GetPointData()->GetArray("notParticles"), nullptr); // wrong length: skipped
    EXPECT_NE(ex.logText.find("skipping"), std::string::npos);

    // Reference fields and set flags come along at every time.
    auto* base = grid->GetPointData()->GetArray("set:base");
    ASSERT_NE(base, nullptr);
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
        EXPECT_EQ(base->GetTuple1(i), ex.cloud.positions[i].y() <= 0.5 ? 1.0 : 0.0);

    // The reference file has the reference positions; time 0 (no D) too.
    auto ref = readVtu(vtkDir / "slopeCase_0.vtu");
    double p[3];
    ref->GetPoint(3, p);
    EXPECT_EQ(p[0], ex.cloud.positions[3][0]);
    ASSERT_NE(ref->GetPointData()->GetArray("cohesion"), nullptr);
    EXPECT_EQ(ref->GetPointData()->GetArray("cohesion")->GetTuple1(0), 5000.0);
}

TEST_P(PdToVtk, CollectionListsEveryTimeInOrder)
{
    ExportedCase ex(GetParam());
    std::ifstream in(ex.root / "VTK" / "slopeCase.pvd");
    std::stringstream s;
    s << in.rdbuf();
    const std::string pvd = s.str();
    auto first = pvd.find("timestep=\"0\"");
    auto second = pvd.find("timestep=\"0.6\"");
    ASSERT_NE(first, std::string::npos) << pvd;
    ASSERT_NE(second, std::string::npos) << pvd;
    EXPECT_LT(first, second);
    EXPECT_NE(pvd.find("file=\"slopeCase_0.6.vtu\""), std::string::npos);
}

// Units and component names as VTK's reader gives them back: vtkDataArray::UNITS_LABEL of each
// array, the field data "units", the component names of vectors (X Y Z) and tensors (XX ... XZ).
// The expected units are those of the quantities (a length in metres, a stress in pascals), not
// the table of the code.
TEST_P(PdToVtk, ArraysCarryUnitsAndComponentNames)
{
    ExportedCase ex(GetParam());
    auto grid = readVtu(ex.root / "VTK" / "slopeCase_0.6.vtu");
    auto unitOfArray = [&](const char* name) -> std::string {
        vtkAbstractArray* a = grid->GetPointData()->GetAbstractArray(name);
        if (!a) return "(no array)";
        vtkInformation* info = a->GetInformation();
        if (!info->Has(vtkDataArray::UNITS_LABEL())) return "(no unit)";
        return info->Get(vtkDataArray::UNITS_LABEL());
    };
    EXPECT_EQ(unitOfArray("D"), "m");
    EXPECT_EQ(unitOfArray("sigma"), "Pa");
    EXPECT_EQ(unitOfArray("damage"), "-");
    EXPECT_EQ(unitOfArray("volume"), "m^3");
    EXPECT_EQ(unitOfArray("material"), "(no unit)"); // a label
    auto* D = grid->GetPointData()->GetArray("D");
    ASSERT_NE(D, nullptr);
    ASSERT_EQ(D->GetNumberOfComponents(), 3);
    for (int c = 0; c < 3; ++c) {
        ASSERT_NE(D->GetComponentName(c), nullptr) << c;
        EXPECT_EQ(std::string(D->GetComponentName(c)), std::string(1, "XYZ"[c]));
    }
    auto* sigma = grid->GetPointData()->GetArray("sigma");
    const char* tensorNames[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
    for (int c = 0; c < 6; ++c) EXPECT_EQ(std::string(sigma->GetComponentName(c)), tensorNames[c]);

    auto* units = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("units"));
    ASSERT_NE(units, nullptr);
    std::vector<std::string> listed;
    for (vtkIdType i = 0; i < units->GetNumberOfValues(); ++i) listed.push_back(units->GetValue(i));
    EXPECT_NE(std::find(listed.begin(), listed.end(), "D [m]"), listed.end());
    EXPECT_NE(std::find(listed.begin(), listed.end(), "sigma [Pa]"), listed.end());
}

// The t = 0 frame (0/ holds only the cohesion input) carries D and U, zero, with their units, so
// that ParaView's reader, which lists the arrays of the first frame, offers them from the start.
TEST_P(PdToVtk, TimeZeroCarriesZeroDisplacementAndVelocity)
{
    ExportedCase ex(GetParam());
    auto grid = readVtu(ex.root / "VTK" / "slopeCase_0.vtu");
    for (const char* name : {"D", "U"}) {
        auto* a = grid->GetPointData()->GetArray(name);
        ASSERT_NE(a, nullptr) << name;
        ASSERT_EQ(a->GetNumberOfComponents(), 3) << name;
        ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(ex.cloud.size())) << name;
        for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(a->GetComponent(i, c), 0.0) << name << " " << i;
    }
    EXPECT_EQ(std::string(grid->GetPointData()->GetArray("U")->GetInformation()->Get(vtkDataArray::UNITS_LABEL())), "m/s");
    // The points stay the reference positions there.
    double p[3];
    grid->GetPoint(5, p);
    EXPECT_EQ(p[1], ex.cloud.positions[5][1]);
}

// A case with particles and no time directory at all (before its first run): the series' one frame
// is the reference configuration at rest, with D and U zero, so that ParaView lists them.
TEST(PdToVtkNoTimes, TheReferenceOnlySeriesCarriesZeroDisplacementAndVelocity)
{
    test::TemporaryDirectory dir;
    const auto root = dir.path() / "fresh";
    const ParticleCloud cloud = writeSmallCase(dir, "fresh", 3, 1);
    const Case c(root);
    VtkExportOptions options; // no times
    std::ostringstream log;
    exportCaseToVtk(c, cloud, options, log);
    std::ifstream pvd(root / "VTK" / "fresh.pvd");
    const std::string collection((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
    EXPECT_NE(collection.find("file=\"fresh_0.vtu\""), std::string::npos) << collection;
    auto grid = readVtu(root / "VTK" / "fresh_0.vtu");
    ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(cloud.size())) << log.str();
    for (const char* name : {"D", "U"}) {
        auto* a = grid->GetPointData()->GetArray(name);
        ASSERT_NE(a, nullptr) << name << "\n" << log.str();
        for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
            for (int k = 0; k < 3; ++k) ASSERT_EQ(a->GetComponent(i, k), 0.0) << name << " " << i;
    }
    EXPECT_EQ(std::string(grid->GetPointData()->GetArray("D")->GetInformation()->Get(vtkDataArray::UNITS_LABEL())), "m");
    EXPECT_NE(grid->GetPointData()->GetArray("volume"), nullptr) << "the reference arrays are there too";
}

// A field file written before PeriSlide wrote dimensions (no `dimensions` in its header) still
// becomes an array, with the unit its name has.
TEST(PdToVtkOldFiles, FieldWithoutDimensionsKeepsItsNamesUnit)
{
    test::TemporaryDirectory dir;
    const auto root = dir.path() / "old";
    const ParticleCloud cloud = writeSmallCase(dir, "old", 2, 1);
    const Case c(root);
    std::string text = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n    object D;\n}\n" +
                       std::to_string(cloud.size()) + "\n(\n";
    for (std::size_t i = 0; i < cloud.size(); ++i) text += "(0.5 0 0)\n";
    dir.write("old/1/D", text + ")\n");
    VtkExportOptions options;
    options.times = listTimeDirectories(root);
    std::ostringstream log;
    exportCaseToVtk(c, cloud, options, log);
    auto grid = readVtu(root / "VTK" / "old_1.vtu");
    auto* D = grid->GetPointData()->GetArray("D");
    ASSERT_NE(D, nullptr) << log.str();
    EXPECT_EQ(D->GetComponent(0, 0), 0.5);
    EXPECT_EQ(std::string(D->GetInformation()->Get(vtkDataArray::UNITS_LABEL())), "m");
}

INSTANTIATE_TEST_SUITE_P(Formats, PdToVtk, ::testing::Values("ascii", "binary"));
