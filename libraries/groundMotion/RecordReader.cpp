#include "groundMotion/RecordReader.hpp"

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>

namespace periSlide {

namespace {

std::vector<std::string> splitLines(const std::string& text)
{
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back(); // CRLF files
        lines.push_back(line);
    }
    return lines;
}

std::string trim(const std::string& s)
{
    auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

std::string upper(std::string s)
{
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

SourceLocation at(const std::filesystem::path& file, std::size_t lineIndex, int column = 0)
{
    return SourceLocation{file.string(), static_cast<int>(lineIndex + 1), column};
}

/// Parse one number token completely (Fortran-style ".1394908E-02" included, and the Fortran
/// double-precision exponent ".1394908D-02"); false if it is not one.
bool parseNumber(std::string token, double& x)
{
    if (token.empty()) return false;
    // A D exponent: a D or d after a digit or point, followed by a digit or a sign.
    for (std::size_t i = 1; i + 1 < token.size(); ++i)
        if ((token[i] == 'D' || token[i] == 'd') && (std::isdigit(static_cast<unsigned char>(token[i - 1])) || token[i - 1] == '.') &&
            (std::isdigit(static_cast<unsigned char>(token[i + 1])) || token[i + 1] == '+' || token[i + 1] == '-'))
            token[i] = 'E';
    errno = 0;
    char* end = nullptr;
    x = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size() && errno != ERANGE && std::isfinite(x);
}

/// Append the whitespace- (or comma-) separated numbers of one line (index `i`, 0-based) to `values`.
void readLineValues(const std::filesystem::path& file, const std::string& line, std::size_t i, std::vector<double>& values)
{
    std::size_t pos = 0;
    while (pos < line.size()) {
        while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
        if (pos >= line.size()) break;
        std::size_t end = pos;
        while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end])) && line[end] != ',') ++end;
        const std::string token = line.substr(pos, end - pos);
        double x = 0;
        if (!parseNumber(token, x))
            throw InputError(at(file, i, static_cast<int>(pos + 1)), "expected a number among the values, found '" + token + "'");
        values.push_back(x);
        pos = end;
        if (pos < line.size() && line[pos] == ',') ++pos;
    }
}

/// Append the numbers of lines [first, end) to `values`.
void readValues(const std::filesystem::path& file, const std::vector<std::string>& lines, std::size_t first,
                std::vector<double>& values, std::size_t* lastValueLine = nullptr)
{
    for (std::size_t i = first; i < lines.size(); ++i) {
        const std::size_t before = values.size();
        readLineValues(file, lines[i], i, values);
        if (lastValueLine && values.size() > before) *lastValueLine = i;
    }
}

/// The longest header line a PEER file is read with.
constexpr std::size_t maxHeaderLine = 512;

/// NPTS of line 4 (digits only, matched by the caller), refused where it does not fit a long.
long parseCount(const std::filesystem::path& file, const std::string& digits)
{
    long n = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc() || ptr != digits.data() + digits.size())
        throw InputError(at(file, 3, 1), "NPTS=" + digits + " is not a number of points (at most " +
                                             std::to_string(std::numeric_limits<long>::max()) + ")");
    return n;
}

std::vector<std::string> splitCommas(const std::string& s)
{
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(s);
    while (std::getline(in, part, ',')) parts.push_back(trim(part));
    while (!parts.empty() && parts.back().empty()) parts.pop_back();
    return parts;
}

} // namespace

GroundMotionRecord readPeerRecord(const std::filesystem::path& file)
{
    const std::string text = readFileToString(file);
    const std::vector<std::string> lines = splitLines(text);
    GroundMotionRecord rec;
    rec.source = file;
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(at(file, 0), "empty file: expected a PEER AT2/VT2/DT2 record");
    if (lines.size() < 4)
        throw InputError(at(file, lines.size() - 1), "a PEER record has 4 header lines; this file has only " +
                                                         std::to_string(lines.size()) + " lines");

    // Line 1: the banner. NGA-West2: "PEER NGA STRONG MOTION DATABASE RECORD"; older (PEA processing):
    // "PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING."
    const std::string banner = upper(trim(lines[0]));
    if (banner.rfind("PEER", 0) != 0 || banner.find("STRONG MOTION DATABASE RECORD") == std::string::npos)
        throw InputError(at(file, 0, 1),
                         "not a PEER AT2/VT2/DT2 record: line 1 should be 'PEER NGA STRONG MOTION DATABASE RECORD' "
                         "(or the older 'PEER STRONG MOTION DATABASE RECORD. PROCESSING BY ...'), found '" +
                             trim(lines[0]) + "'. To read a file of values with another header, use format "
                             "valueList with headerLines, dt and units.");
    rec.format = banner.find("NGA") != std::string::npos ? "PEER NGA-West2" : "PEER (PEA)";

    // Line 2: "event, date, station, component" (NGA) or "EVENT DATE TIME, STATION, COMPONENT" (older).
    {
        auto parts = splitCommas(lines[1]);
        static const std::regex datePattern(R"((\d{1,2}/\d{1,2}/\d{2,4}))");
        if (parts.size() >= 4) {
            rec.event = parts[0];
            rec.date = parts[1];
            rec.component = parts.back();
            for (std::size_t i = 2; i + 1 < parts.size(); ++i) rec.station += (i > 2 ? ", " : "") + parts[i];
        } else if (parts.size() == 3) {
            std::smatch m;
            if (std::regex_search(parts[0], m, datePattern)) {
                rec.event = trim(parts[0].substr(0, static_cast<std::size_t>(m.position(0))));
                rec.date = trim(parts[0].substr(static_cast<std::size_t>(m.position(0))));
            } else {
                rec.event = parts[0];
            }
            rec.station = parts[1];
            rec.component = parts[2];
        } else {
            rec.event = trim(lines[1]);
        }
    }

    // Line 3: "<QUANTITY> TIME SERIES IN UNITS OF <UNITS>" (older: TIME HISTORY).
    {
        const std::string l3 = upper(trim(lines[2]));
        if (l3.rfind("ACCELERATION", 0) == 0) rec.quantity = MotionQuantity::acceleration;
        else if (l3.rfind("VELOCITY", 0) == 0) rec.quantity = MotionQuantity::velocity;
        else if (l3.rfind("DISPLACEMENT", 0) == 0) rec.quantity = MotionQuantity::displacement;
        else
            throw InputError(at(file, 2, 1), "line 3 should say 'ACCELERATION|VELOCITY|DISPLACEMENT TIME SERIES IN "
                                             "UNITS OF ...', found '" + trim(lines[2]) + "'");
        const auto pos = l3.find("UNITS OF");
        if (pos == std::string::npos)
            throw InputError(at(file, 2, 1), "line 3 does not give the units ('... IN UNITS OF G'): '" + trim(lines[2]) + "'");
        std::string u = trim(trim(lines[2]).substr(pos + 8));
        u = u.substr(0, u.find_first_of(" \t,"));
        rec.units = u;
        try {
            (void)unitFactorToSI(rec.units, rec.quantity);
        } catch (const Error& e) {
            throw InputError(at(file, 2, static_cast<int>(pos + 10)), e.what());
        }
    }

    // Line 4: "NPTS=  7995, DT=  .0050 SEC, [filter poles]" or the older "7995  0.0050  NPTS, DT".
    long npts = -1;
    {
        const std::string& l4 = lines[3];
        // PEER's line 4 is some 80 characters; the regular expressions below recurse once per
        // character (libstdc++), so a long garbage line would overflow the stack.
        if (l4.size() > maxHeaderLine)
            throw InputError(at(file, 3, 1), "line 4 is " + std::to_string(l4.size()) + " characters long, more than the " +
                                                 std::to_string(maxHeaderLine) + " of a PEER header line ('NPTS= n, DT= dt SEC')");
        static const std::regex nga(R"(NPTS\s*=\s*(\d+)\s*,?\s*DT\s*=\s*([-+0-9.EeDd]+)\s*(SEC)?\s*,?\s*(.*))",
                                    std::regex::icase);
        static const std::regex old(R"(^\s*(\d+)\s+([-+0-9.Ee]+)\s+NPTS\s*,\s*DT\s*(.*))", std::regex::icase);
        std::smatch m;
        std::string dtText, note;
        if (std::regex_search(l4, m, nga)) {
            npts = parseCount(file, m[1].str());
            dtText = m[2].str();
            note = trim(m[4].str());
        } else if (std::regex_search(l4, m, old)) {
            npts = parseCount(file, m[1].str());
            dtText = m[2].str();
            note = trim(m[3].str());
        } else {
            const bool hasNpts = upper(l4).find("NPTS") != std::string::npos;
            throw InputError(at(file, 3, 1), std::string("line 4 should be 'NPTS= n, DT= dt SEC' (or the older 'n dt NPTS, DT'); ") +
                                                 (hasNpts ? "no DT found" : "no NPTS found") + " in '" + trim(l4) + "'");
        }
        double dt = 0;
        if (!parseNumber(dtText, dt) || !(dt > 0))
            throw InputError(at(file, 3, 1), "DT must be a positive number, found '" + dtText + "'");
        rec.dt = dt;
        while (!note.empty() && (note.back() == ',' || note.back() == ' ')) note.pop_back();
        rec.headerNote = note;
    }
    if (npts <= 0) throw InputError(at(file, 3, 1), "NPTS must be positive");

    std::size_t lastLine = 3;
    readValues(file, lines, 4, rec.values, &lastLine);
    if (rec.values.empty()) throw InputError(at(file, 4), "no values after the header (NPTS=" + std::to_string(npts) + ")");
    if (static_cast<long>(rec.values.size()) != npts)
        throw InputError(at(file, lastLine), "line 4 says NPTS=" + std::to_string(npts) + " but the file has " +
                                                 std::to_string(rec.values.size()) + " values" +
                                                 (static_cast<long>(rec.values.size()) < npts ? " (truncated?)" : ""));
    return rec;
}

GroundMotionRecord readTwoColumnRecord(const std::filesystem::path& file, const std::string& units, MotionQuantity quantity)
{
    const std::vector<std::string> lines = splitLines(readFileToString(file));
    GroundMotionRecord rec;
    rec.source = file;
    rec.format = "two-column";
    rec.quantity = quantity;
    rec.units = units;
    (void)unitFactorToSI(units, quantity);
    std::vector<double> times;
    std::vector<std::size_t> rowLine; // the line (0-based) of each row
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string line = lines[i];
        for (const char* c : {"#", "//"})
            if (auto p = line.find(c); p != std::string::npos) line = line.substr(0, p);
        if (trim(line).empty()) continue;
        std::vector<double> row;
        readLineValues(file, line, i, row);
        if (row.size() != 2)
            throw InputError(at(file, i, 1), "expected two columns (time value), found " + std::to_string(row.size()));
        if (!times.empty() && !(row[0] > times.back()))
            throw InputError(at(file, i, 1), "times must increase: " + formatNumber(row[0]) + " s follows " + formatNumber(times.back()) +
                                                 " s (line " + std::to_string(rowLine.back() + 1) + ")");
        times.push_back(row[0]);
        rec.values.push_back(row[1]);
        rowLine.push_back(i);
    }
    if (rec.values.size() < 2)
        throw InputError(at(file, rowLine.empty() ? 0 : rowLine.back()), "a two-column record needs at least two rows, found " +
                                                                             std::to_string(rec.values.size()));
    // Every step must equal the first one to 1e-6 of it: an uneven row is the first whose step
    // differs, reported with its own step. dt is then the mean step (least affected by rounding).
    const double first = times[1] - times[0];
    for (std::size_t i = 2; i < times.size(); ++i) {
        const double step = times[i] - times[i - 1];
        if (std::abs(step - first) > 1e-6 * first + 1e-12)
            throw InputError(at(file, rowLine[i], 1), "times must be evenly spaced: the step from the previous row (line " +
                                                          std::to_string(rowLine[i - 1] + 1) + ") to this one is " + formatNumber(step) +
                                                          " s, the first rows' step is " + formatNumber(first) + " s");
    }
    rec.dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
    return rec;
}

GroundMotionRecord readValueListRecord(const std::filesystem::path& file, int headerLines, double dt,
                                       const std::string& units, MotionQuantity quantity)
{
    const std::vector<std::string> lines = splitLines(readFileToString(file));
    GroundMotionRecord rec;
    rec.source = file;
    rec.format = "value list";
    rec.quantity = quantity;
    rec.units = units;
    (void)unitFactorToSI(units, quantity);
    if (!(dt > 0)) throw Error(file.string() + ": dt must be positive for a value list");
    rec.dt = dt;
    if (headerLines < 0) throw Error(file.string() + ": headerLines must be >= 0");
    if (!lines.empty()) rec.event = trim(lines[0]);
    readValues(file, lines, static_cast<std::size_t>(headerLines), rec.values);
    if (rec.values.empty()) throw InputError(at(file, static_cast<std::size_t>(headerLines)), "no values in the file");
    return rec;
}

} // namespace periSlide
