#include "studies/RecordChecksum.hpp"

#include "core/AtomicFile.hpp"

#include <boost/crc.hpp>

#include <cstdio>

namespace periSlide {

std::string recordChecksum(const std::filesystem::path& file)
{
    const std::string bytes = readFileToString(file);
    boost::crc_32_type crc;
    crc.process_bytes(bytes.data(), bytes.size());
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(crc.checksum()));
    return hex;
}

} // namespace periSlide
