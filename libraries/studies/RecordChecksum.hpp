#pragma once
// The checksum a study's manifest keeps of each record file, so that a rerun can tell the record
// is the one the study was made with.

#include <filesystem>
#include <string>

namespace periSlide {

/// CRC-32 (the ISO-HDLC polynomial of zlib, gzip and PNG; Boost.CRC) of the file's bytes, as 8 hex
/// digits. An IOError when the file cannot be read.
std::string recordChecksum(const std::filesystem::path& file);

} // namespace periSlide
