#pragma once
// The OpenFOAM file header: a banner comment and the `FoamFile { ... }` dictionary that names
// the file's class, format and object. Every file PeriSlide writes starts with one.

#include "core/Dictionary.hpp"

#include <filesystem>
#include <ostream>
#include <string>

namespace periSlide {

enum class WriteFormat { ascii, binary };

WriteFormat parseWriteFormat(const std::string& word, const SourceLocation& where);
std::string toString(WriteFormat f);

struct FoamFileHeader {
    std::string className = "dictionary";
    std::string object;
    std::string location;      // e.g. "constant/particles" or "0.6"; empty: not written
    WriteFormat format = WriteFormat::ascii;
    std::string dimensions = "";  // a field's "[0 1 0 0 0 0 0]" (core/FieldUnits); empty: not written
    std::string unit = "";        // its unit, written as a comment after the dimensions ("m")
};

/// Write the banner and the FoamFile dictionary.
void writeFoamFileHeader(std::ostream& os, const FoamFileHeader& header);

/// Write a dictionary file (header + entries), atomically.
void writeDictionaryFile(const std::filesystem::path& path, const Dictionary& dict, FoamFileHeader header = {});

/// Read a dictionary file and check that its FoamFile class (if given) is `expectedClass`.
Dictionary readDictionaryFile(const std::filesystem::path& path, const std::string& expectedClass = "");

} // namespace periSlide
