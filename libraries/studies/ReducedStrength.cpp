#include "studies/ReducedStrength.hpp"

#include "core/DictionaryEditor.hpp"
#include "core/Field.hpp"

#include <cmath>
#include <limits>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

constexpr double degree = 3.14159265358979323846 / 180.0;

} // namespace

Dictionary SoilStrength::toDictionary() const
{
    Dictionary d;
    d.setValue("cohesion", cohesion);
    d.setValue("frictionAngle", frictionAngle);
    if (dilationAngle) d.setValue("dilationAngle", *dilationAngle);
    if (tensionCutoff) d.setValue("tensionCutoff", *tensionCutoff);
    return d;
}

double reducedAngle(double degrees, double srf) { return std::atan(std::tan(degrees * degree) / srf) / degree; }

SoilStrength reduceStrength(const SoilStrength& s, double srf)
{
    SoilStrength r;
    r.cohesion = s.cohesion / srf;
    r.frictionAngle = reducedAngle(s.frictionAngle, srf);
    if (s.dilationAngle) r.dilationAngle = reducedAngle(*s.dilationAngle, srf);
    if (s.tensionCutoff) r.tensionCutoff = *s.tensionCutoff / srf;
    return r;
}

SoilStrength readSoilStrength(const fs::path& file)
{
    const Dictionary d = readDictionaryFile(file);
    const std::string model = d.get<std::string>("model");
    if (model != "druckerPrager" && model != "DruckerPrager") // the old spelling, as pdFoam still reads it
        throw InputError(d.valueLocation("model"), "the strength-reduction method needs a Drucker-Prager soil ('model "
                                                   "druckerPrager;'), got '" + model + "'");
    SoilStrength s;
    s.cohesion = d.get<double>("cohesion", Range::nonNegative().meaning("(Pa)"));
    s.frictionAngle = d.get<double>("frictionAngle", Range::inRange(0, 90).openAbove().meaning("(degrees)"));
    if (d.found("dilationAngle"))
        s.dilationAngle = d.get<double>("dilationAngle", Range::inRange(0, s.frictionAngle).meaning("(degrees: at most frictionAngle)"));
    if (d.found("tensionCutoff")) s.tensionCutoff = d.get<double>("tensionCutoff", Range::nonNegative().meaning("(Pa)"));
    for (const char* modulus : {"Hc", "Hphi", "Hpsi"})
        if (d.found(modulus) && d.get<double>(modulus) != 0)
            throw InputError(d.valueLocation(modulus), std::string("'") + modulus +
                                                           "' is non-zero: the strength reduction of a hardening or softening "
                                                           "soil is not supported (only cohesion, frictionAngle, dilationAngle, "
                                                           "tensionCutoff are reduced)");
    return s;
}

void writeSoilStrength(const fs::path& file, const SoilStrength& r)
{
    DictionaryEditor editor(file);
    editor.set("cohesion", formatNumber(r.cohesion));
    editor.set("frictionAngle", formatNumber(r.frictionAngle));
    if (r.dilationAngle) editor.set("dilationAngle", formatNumber(*r.dilationAngle));
    if (r.tensionCutoff) editor.set("tensionCutoff", formatNumber(*r.tensionCutoff));
    editor.write();
}

void checkStrengthFieldsSupported(const fs::path& zeroDir)
{
    for (const char* name : {"frictionAngle", "dilationAngle"})
        if (fs::exists(zeroDir / name))
            throw Error((zeroDir / name).string() + ": a per-particle " + name +
                        " field is not supported by the strength-reduction method here (only 0/cohesion is divided by "
                        "SRF); give the angle in constant/materialProperties");
}

bool reduceStrengthFields(const fs::path& zeroDir, double srf, WriteFormat format)
{
    checkStrengthFieldsSupported(zeroDir);
    const fs::path file = zeroDir / "cohesion";
    if (!fs::exists(file)) return false;
    std::vector<double> c = readField<double>(file);
    for (double& x : c) x /= srf;
    writeField(file, c, FieldWriteOptions{format, 17, "0"});
    return true;
}

} // namespace periSlide
