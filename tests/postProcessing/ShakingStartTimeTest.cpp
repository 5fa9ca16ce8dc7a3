// The shaking stage's start (pdFoam's postProcessing/pdFoam/timeInfo) in the outputs: as field
// data `shakingStartTime` of every VTK frame (read back with VTK's own reader) and in the run-out
// history; nothing of it without the file. And an application's -time that selects nothing is an
// error (exit 1) listing the times, its earlier outputs byte for byte as they were.

#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"
#include "particles/ParticleGenerator.hpp"
#include "postProcessing/ParticleFieldsToVtk.hpp"
#include "postProcessing/RunoutHistory.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdlib>
#include <sstream>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

struct ShakenCase {
    test::TemporaryDirectory dir;
    fs::path root;
    ParticleCloud cloud;
    explicit ShakenCase(bool withTimeInfo)
    {
        root = dir.path() / "slope";
        dir.write("slope/system/controlDict", "writeFormat ascii; writePrecision 17;");
        cloud = generateParticles(Dictionary::parse("dx 0.5; regions { s { type polygon; vertices ((0 0) (6 0) (4 2) (0 2)); } }",
                                                    "blockParticlesDict"));
        Case c(root);
        writeParticleCloud(c, cloud);
        for (const char* t : {"0.6", "1.2"}) {
            std::vector<Vector3> D(cloud.size(), Vector3(0.01 * std::stod(t), 0, 0));
            writeField(root / t / "D", D, c.outputSettings().fieldOptions(t));
        }
        if (withTimeInfo) dir.write("slope/postProcessing/pdFoam/timeInfo", "deltaT 1.2e-3;\nendTime 1.2;\nshakingStartTime 0.5148;\n");
    }
    int run(const std::string& app, const std::string& options, std::string& err) const
    {
        const fs::path errFile = dir.path() / "stderr.txt";
        const std::string cmd = (test::binaryDir() / "bin" / app).string() + " -case '" + root.string() + "' " + options +
                                " > /dev/null 2> '" + errFile.string() + "'";
        const int status = std::system(cmd.c_str());
        err = fs::exists(errFile) ? readFileToString(errFile) : "";
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
};

vtkDataArray* fieldData(vtkUnstructuredGrid* grid, const char* name) { return grid->GetFieldData()->GetArray(name); }

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const fs::path& p)
{
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(p.c_str());
    reader->Update();
    return reader->GetOutput();
}

// Every file under `dir`, path -> contents.
std::map<std::string, std::string> filesUnder(const fs::path& dir)
{
    std::map<std::string, std::string> files;
    if (!fs::exists(dir)) return files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files[e.path().string()] = readFileToString(e.path());
    return files;
}

} // namespace

TEST(ShakingStartTime, EveryVtkFrameCarriesIt)
{
    ShakenCase shaken(true);
    Case c(shaken.root);
    VtkExportOptions options;
    options.times = listTimeDirectories(shaken.root);
    std::ostringstream log;
    exportCaseToVtk(c, shaken.cloud, options, log);
    for (const char* t : {"0.6", "1.2"}) {
        auto grid = readVtu(shaken.root / "VTK" / ("slope_" + std::string(t) + ".vtu"));
        ASSERT_GT(grid->GetNumberOfPoints(), 0) << t;
        auto* start = fieldData(grid, "shakingStartTime");
        ASSERT_NE(start, nullptr) << t;
        EXPECT_EQ(start->GetNumberOfTuples(), 1);
        EXPECT_EQ(start->GetTuple1(0), 0.5148);
    }

    ShakenCase still(false); // never shaken (or written before): no field data, as before
    Case c2(still.root);
    options.times = listTimeDirectories(still.root);
    exportCaseToVtk(c2, still.cloud, options, log);
    auto grid = readVtu(still.root / "VTK" / "slope_1.2.vtu");
    ASSERT_GT(grid->GetNumberOfPoints(), 0);
    EXPECT_EQ(fieldData(grid, "shakingStartTime"), nullptr);
}

TEST(ShakingStartTime, TheRunoutHistorySaysIt)
{
    ShakenCase shaken(true);
    Case c(shaken.root);
    std::ostringstream log;
    const auto definition = RunoutDefinition::read(Dictionary(), 2, shaken.cloud.dx);
    writeRunoutHistory(c, definition, computeRunoutHistory(c, shaken.cloud, definition, c.times(), log), log);
    const std::string dat = readFileToString(c.postProcessing("runout") / "runout.dat");
    EXPECT_NE(dat.find("\n# shakingStartTime 0.5148 s"), std::string::npos) << dat;
    EXPECT_EQ(readDictionaryFile(c.postProcessing("runout") / "runoutSummary").get<double>("shakingStartTime"), 0.5148);
}

TEST(ShakingStartTime, AnEmptyTimeSelectionIsAnErrorAndLeavesTheOutputs)
{
    ShakenCase shaken(true);
    std::string err;
    ASSERT_EQ(shaken.run("pdToVTK", "", err), 0) << err;
    ASSERT_EQ(shaken.run("computeRunout", "", err), 0) << err;
    ASSERT_EQ(shaken.run("surfaceProfile", "", err), 0) << err;
    const auto vtk = filesUnder(shaken.root / "VTK"), post = filesUnder(shaken.root / "postProcessing");
    ASSERT_FALSE(vtk.empty());
    for (const char* app : {"pdToVTK", "computeRunout", "surfaceProfile", "plotParticles"}) {
        EXPECT_EQ(shaken.run(app, "-time 7", err), 1) << app;
        EXPECT_NE(err.find("-time selects no time directory"), std::string::npos) << app << ": " << err;
        EXPECT_NE(err.find("it has 0.6 1.2"), std::string::npos) << app << ": " << err;
    }
    EXPECT_EQ(filesUnder(shaken.root / "VTK"), vtk);
    EXPECT_EQ(filesUnder(shaken.root / "postProcessing"), post);
    // Within half a step (0.6 ms) of 1.2: selected.
    EXPECT_EQ(shaken.run("pdToVTK", "-time 1.2005", err), 0) << err;
}
