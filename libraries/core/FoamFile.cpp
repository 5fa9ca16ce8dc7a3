#include "core/FoamFile.hpp"

#include "core/AtomicFile.hpp"
#include "core/Version.hpp"

namespace periSlide {

WriteFormat parseWriteFormat(const std::string& word, const SourceLocation& where)
{
    if (word == "ascii") return WriteFormat::ascii;
    if (word == "binary") return WriteFormat::binary;
    throw InputError(where, "unknown write format '" + word + "'; expected ascii or binary");
}

std::string toString(WriteFormat f) { return f == WriteFormat::ascii ? "ascii" : "binary"; }

void writeFoamFileHeader(std::ostream& os, const FoamFileHeader& h)
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  PeriSlide " << versionString() << ": earthquake-triggered landslides with peridynamics\n"
          "\\*---------------------------------------------------------------------------*/\n";
    os << "FoamFile\n{\n";
    os << "    version     2.0;\n";
    os << "    format      " << toString(h.format) << ";\n";
    if (h.format == WriteFormat::binary) os << "    arch        \"LSB;label=64;scalar=64\";\n";
    os << "    class       " << h.className << ";\n";
    if (!h.location.empty()) os << "    location    \"" << h.location << "\";\n";
    if (!h.object.empty()) os << "    object      " << h.object << ";\n";
    if (!h.dimensions.empty())
        os << "    dimensions  " << h.dimensions << ";" << (h.unit.empty() ? "" : "  // " + h.unit) << "\n";
    os << "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

void writeDictionaryFile(const std::filesystem::path& path, const Dictionary& dict, FoamFileHeader header)
{
    if (header.object.empty()) header.object = path.filename().string();
    writeFileAtomically(path, [&](std::ostream& os) {
        writeFoamFileHeader(os, header);
        Dictionary body = dict.clone();
        body.remove("FoamFile");
        body.write(os);
        os << "\n// ************************************************************************* //\n";
    });
}

Dictionary readDictionaryFile(const std::filesystem::path& path, const std::string& expectedClass)
{
    Dictionary d = Dictionary::readFile(path);
    if (!expectedClass.empty() && d.isDictionary("FoamFile")) {
        const Dictionary& h = d.subDict("FoamFile");
        if (h.findEntry("class")) {
            std::string cls = h.get<std::string>("class");
            if (cls != expectedClass)
                throw InputError(h.entry("class").where,
                                 "the file is of class '" + cls + "', expected '" + expectedClass + "'");
        }
    }
    return d;
}

} // namespace periSlide
