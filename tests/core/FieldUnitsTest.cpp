// Field files carry their dimensions ([kg m s K mol A cd], OpenFOAM's order) in the header, read
// back as written; files without them (written before) still read; a malformed one is an error
// that names the file. The expected dimensions are the SI definitions (a pascal is kg m^-1 s^-2),
// written here by hand.

#include "core/Field.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace periSlide;

namespace {

std::string readText(const std::filesystem::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Dimensions dims(int kg, int m, int s) { return Dimensions{{kg, m, s, 0, 0, 0, 0}}; }

} // namespace

TEST(FieldUnits, WrittenInTheHeaderAndReadBack)
{
    test::TemporaryDirectory dir;
    for (const auto format : {WriteFormat::ascii, WriteFormat::binary}) {
        const FieldWriteOptions o{format, 8, "0.5"};
        writeField(dir.path() / "D", std::vector<Vector3>{{1, 2, 0}, {3, 4, 0}}, o);
        writeField(dir.path() / "U", std::vector<Vector3>{{1, 2, 0}}, o);
        writeField(dir.path() / "sigma", std::vector<SymmTensor>(3), o);
        writeField(dir.path() / "equivalentPlasticStrain", std::vector<double>{0.1}, o);
        writeField(dir.path() / "frictionAngle", std::vector<double>{30}, o);
        writeField(dir.path() / "failed", std::vector<label>{0, 1}, o);
        writeField(dir.path() / "somethingElse", std::vector<double>{1}, o);

        EXPECT_EQ(fieldDimensions(dir.path() / "D"), dims(0, 1, 0));
        EXPECT_EQ(fieldDimensions(dir.path() / "U"), dims(0, 1, -1));
        EXPECT_EQ(fieldDimensions(dir.path() / "sigma"), dims(1, -1, -2));
        EXPECT_EQ(fieldDimensions(dir.path() / "equivalentPlasticStrain"), dims(0, 0, 0));
        EXPECT_EQ(fieldDimensions(dir.path() / "frictionAngle"), dims(0, 0, 0));
        EXPECT_EQ(fieldDimensions(dir.path() / "failed"), std::nullopt);        // a label: no unit
        EXPECT_EQ(fieldDimensions(dir.path() / "somethingElse"), std::nullopt); // unknown: none claimed

        // OpenFOAM's text, with the unit in a comment; the values read as before.
        const std::string d = readText(dir.path() / "D");
        EXPECT_NE(d.find("    dimensions  [0 1 0 0 0 0 0];  // m\n"), std::string::npos) << d;
        EXPECT_NE(readText(dir.path() / "sigma").find("[1 -1 -2 0 0 0 0];  // Pa"), std::string::npos);
        EXPECT_NE(readText(dir.path() / "frictionAngle").find("[0 0 0 0 0 0 0];  // deg"), std::string::npos);
        EXPECT_EQ(readField<Vector3>(dir.path() / "D")[1], Vector3(3, 4, 0));
        EXPECT_EQ(readField<double>(dir.path() / "frictionAngle")[0], 30.0);

        // Units of the file (degrees stay degrees) and of the pictures' labels.
        EXPECT_EQ(unitOf("sigma", fieldDimensions(dir.path() / "sigma")), "Pa");
        EXPECT_EQ(unitOf("frictionAngle", fieldDimensions(dir.path() / "frictionAngle")), "deg");
        EXPECT_EQ(unitOf("somethingElse", dims(0, 1, -2)), "m/s^2");
    }
    EXPECT_EQ(labelWithUnit("D", "magnitude"), "|D| [m]");
    EXPECT_EQ(labelWithUnit("sigma", "xy"), "sigma_xy [Pa]");
    EXPECT_EQ(labelWithUnit("equivalentPlasticStrain"), "equivalentPlasticStrain [-]");
    EXPECT_EQ(labelWithUnit("unknownField"), "unknownField");
}

TEST(FieldUnits, AnOldFileWithoutDimensionsStillReads)
{
    test::TemporaryDirectory dir;
    const auto p = dir.write("D", "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n    object D;\n}\n"
                                  "2\n(\n(1 2 0)\n(3 4 0)\n)\n");
    EXPECT_EQ(fieldDimensions(p), std::nullopt);
    EXPECT_EQ(readField<Vector3>(p)[1], Vector3(3, 4, 0));
    EXPECT_EQ(unitOf("D", fieldDimensions(p)), "m"); // from its name
}

TEST(FieldUnits, MalformedDimensionsAreAnErrorNamingTheFile)
{
    test::TemporaryDirectory dir;
    const auto p = dir.write("D", "FoamFile\n{\n    class vectorField;\n    dimensions [0 1 0];\n}\n1\n(\n(1 2 0)\n)\n");
    try {
        readField<Vector3>(p);
        FAIL() << "three exponents were accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("kg m s K mol A cd"), std::string::npos) << e.what();
    }
    EXPECT_THROW(fieldDimensions(p), InputError);
}

TEST(FieldUnits, DimensionsSymbolsAreTheSIUnits)
{
    EXPECT_EQ(dims(1, -1, -2).symbol(), "Pa");
    EXPECT_EQ(dims(0, 1, -2).symbol(), "m/s^2");
    EXPECT_EQ(dims(1, 2, -2).symbol(), "J");
    EXPECT_EQ(dims(0, 0, 0).symbol(), "-");
    EXPECT_EQ((Dimensions{{{0, 0, -1, 1, 0, 0, 0}}}).symbol(), "s^-1 K");
    EXPECT_EQ(Dimensions::parse("[0 1 -1 0 0 0 0]"), dims(0, 1, -1));
    EXPECT_EQ(Dimensions::parse("[0 1 -1 0 0]"), dims(0, 1, -1)); // OpenFOAM's five-entry form
    EXPECT_EQ(Dimensions::parse("[0 1 x 0 0 0 0]"), std::nullopt);
    EXPECT_EQ(Dimensions::parse("[0 1 0 0 0 0 0 0]"), std::nullopt);
}
