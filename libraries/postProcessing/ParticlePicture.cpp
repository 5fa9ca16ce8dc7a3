#include "postProcessing/ParticlePicture.hpp"

#include "core/AtomicFile.hpp"
#include "core/GnuplotFigure.hpp"
#include "postProcessing/DisplacementField.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

std::size_t checkOverlayFile(const std::filesystem::path& file)
{
    if (!std::filesystem::is_regular_file(file)) throw IOError(file.string(), "-overlay: no such file");
    std::istringstream in(readFileToString(file));
    std::string line;
    std::size_t points = 0;
    for (int number = 1; std::getline(in, line); ++number) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream words(line);
        std::string x, y;
        words >> x >> y;
        auto finite = [](const std::string& w) {
            if (w.empty()) return false;
            double v = 0;
            const char* begin = w.data() + (w[0] == '+' ? 1 : 0);
            const auto [ptr, ec] = std::from_chars(begin, w.data() + w.size(), v);
            return ec == std::errc() && ptr == w.data() + w.size() && std::isfinite(v);
        };
        if (!finite(x) || !finite(y))
            throw InputError({file.string(), number, static_cast<int>(first) + 1},
                             "-overlay: expected a point 'x y' (two finite numbers), found '" + line.substr(first, 60) + "'");
        ++points;
    }
    if (points == 0) throw InputError({file.string(), 1, 1}, "-overlay: the file holds no point 'x y'");
    return points;
}

std::pair<double, double> parseColourRange(const std::string& spec)
{
    const auto colon = spec.find(':');
    try {
        if (colon == std::string::npos) throw std::invalid_argument("no colon");
        std::size_t used = 0;
        const double lo = std::stod(spec.substr(0, colon), &used);
        const double hi = std::stod(spec.substr(colon + 1));
        if (!(hi > lo)) throw std::invalid_argument("empty");
        return {lo, hi};
    } catch (const std::exception&) {
        throw Error("-range: expected MIN:MAX with MIN < MAX, found '" + spec + "'");
    }
}

PictureOptions::Slice parseSlice(const std::string& spec)
{
    const auto colon = spec.find(':');
    const std::string axis = spec.substr(0, colon);
    try {
        if (colon == std::string::npos || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z') throw std::invalid_argument("axis");
        std::size_t used = 0;
        const std::string number = spec.substr(colon + 1);
        const double value = std::stod(number, &used);
        if (used != number.size() || !std::isfinite(value)) throw std::invalid_argument("value");
        return {axis[0] - 'x', value};
    } catch (const std::exception&) {
        throw Error("-slice: expected AXIS:VALUE with AXIS x, y or z and VALUE a coordinate in m (e.g. z:10), found '" + spec + "'");
    }
}

std::vector<std::size_t> slicedParticles(const ParticleCloud& cloud, const PictureOptions& o)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (!o.slice || std::abs(cloud.positions[i][o.slice->axis] - o.slice->value) <= 0.5 * cloud.dx * (1 + 1e-9)) out.push_back(i);
    if (out.empty()) {
        const auto [lo, hi] = cloud.boundingBox();
        const int a = o.slice->axis;
        throw Error("-slice " + std::string(1, char('x' + a)) + ":" + formatNumber(o.slice->value) + ": no particle within dx/2 = " +
                    formatNumber(0.5 * cloud.dx) + " m of it; the particles' " + std::string(1, char('x' + a)) + " is in [" +
                    formatNumber(lo[a]) + ", " + formatNumber(hi[a]) + "]");
    }
    return out;
}

std::vector<double> fieldComponent(const std::filesystem::path& file, const std::string& component)
{
    const std::string cls = fieldClass(file);
    std::vector<double> out;
    if (cls == "scalarField") return readField<double>(file);
    if (cls == "labelField") {
        for (label v : readField<label>(file)) out.push_back(static_cast<double>(v));
        return out;
    }
    if (cls == "vectorField") {
        static const std::vector<std::string> names{"x", "y", "z"};
        const auto vs = readField<Vector3>(file);
        auto it = std::find(names.begin(), names.end(), component);
        if (component != "magnitude" && it == names.end())
            throw Error("-component " + component + ": a vector field has components x, y, z or magnitude");
        for (const auto& v : vs) out.push_back(component == "magnitude" ? v.norm() : v[it - names.begin()]);
        return out;
    }
    if (cls == "symmTensorField") {
        static const std::vector<std::string> names{"xx", "xy", "xz", "yy", "yz", "zz"};
        auto it = std::find(names.begin(), names.end(), component);
        if (it == names.end()) throw Error("-component " + component + ": a symmetric tensor has xx xy xz yy yz zz");
        for (const auto& t : readField<SymmTensor>(file)) out.push_back(t.component[it - names.begin()]);
        return out;
    }
    throw IOError(file.string(), "class '" + cls + "' is not a particle field");
}

namespace {

struct PictureData {
    std::vector<Vector3> points;
    std::vector<double> values;
    bool scalar = false;
};

PictureData pictureData(const Case& c, const ParticleCloud& cloud, const TimeDirectory& time, const PictureOptions& o)
{
    const auto fieldFile = c.timePath(time.name) / o.field;
    if (!std::filesystem::exists(fieldFile))
        throw IOError(fieldFile.string(), "no field '" + o.field + "' at time " + time.name);
    PictureData d;
    d.values = fieldComponent(fieldFile, o.component);
    if (d.values.size() != cloud.size())
        throw IOError(fieldFile.string(), "holds " + std::to_string(d.values.size()) + " values for " + std::to_string(cloud.size()) + " particles");
    d.points = cloud.positions;
    if (!o.referencePositions)
        if (const auto D = readDisplacementField(c, time.name, cloud.size()))
            for (std::size_t i = 0; i < d.points.size(); ++i) d.points[i] += (*D)[i];
    const std::string type = fieldClass(fieldFile);
    d.scalar = type == "scalarField" || type == "labelField";
    if (o.slice || o.view == "top") {
        // The slice's particles; seen from the top, in order of height (gnuplot draws the last on top).
        std::vector<std::size_t> order = slicedParticles(cloud, o);
        if (o.view == "top")
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d.points[a].y() < d.points[b].y(); });
        PictureData kept;
        kept.scalar = d.scalar;
        for (std::size_t i : order) {
            kept.points.push_back(d.points[i]);
            kept.values.push_back(d.values[i]);
        }
        return kept;
    }
    return d;
}

std::pair<Vector3, Vector3> extent(const ParticleCloud& cloud, const std::vector<Vector3>& points)
{
    auto [lo, hi] = cloud.boundingBox();
    for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return {lo, hi};
}

} // namespace

PictureOptions commonPictureFrame(const Case& c, const ParticleCloud& cloud, const std::vector<TimeDirectory>& times,
                                  PictureOptions options)
{
    std::optional<std::pair<Vector3, Vector3>> frame;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& t : times) {
        const PictureData d = pictureData(c, cloud, t, options);
        const auto e = extent(cloud, d.points);
        frame = frame ? std::make_pair(frame->first.cwiseMin(e.first), frame->second.cwiseMax(e.second)) : e;
        for (double v : d.values) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (frame) options.frame = frame;
    if (!options.range && hi >= lo) options.range = std::make_pair(lo, hi > lo ? hi : lo + std::max(1e-12, std::abs(lo) * 1e-6));
    return options;
}

void drawParticlePicture(const Case& c, const ParticleCloud& cloud, const TimeDirectory& time, const PictureOptions& o,
                         std::ostream& log)
{
    const PictureData d = pictureData(c, cloud, time, o);
    const auto& points = d.points;
    const auto& values = d.values;
    if (o.view != "side" && o.view != "top") throw Error("-view " + o.view + ": the views are side (x-y) and top (x-z, seen from +y)");
    const bool top = o.view == "top";
    const int h = 0, v = top ? 2 : 1; // the coordinates drawn across and up the picture
    std::string label = d.scalar ? o.field : o.field + "_" + o.component;
    if (top) label += "_top";
    if (o.slice) label += "_slice" + std::string(1, char('x' + o.slice->axis)) + formatNumber(o.slice->value);
    const std::string labelAndUnit = labelWithUnit(o.field, d.scalar ? "" : o.component);
    const auto dir = c.postProcessing("plotParticles");
    const auto dat = dir / (label + "_" + time.name + ".dat");
    writeFileAtomically(dat, [&](std::ostream& os) {
        os << "# x [m]  " << (top ? "z" : "y") << " [m]  " << labelAndUnit << " at t = " << time.name << " s\n" << std::setprecision(8);
        for (std::size_t i = 0; i < points.size(); ++i) os << points[i][h] << ' ' << points[i][v] << ' ' << values[i] << '\n';
    });

    // Point size: about one lattice spacing on the picture, so the body looks solid.
    const auto [lo, hi] = o.frame ? *o.frame : extent(cloud, points);
    const double width = std::max(hi[h] - lo[h], 1e-12), height = std::max(hi[v] - lo[v], 1e-12);
    const int pixelsX = 1200;
    const int pixelsY = std::clamp(static_cast<int>(pixelsX * height / width) + 160, 300, 1200);
    const double pointSize = std::clamp(0.9 * cloud.dx / width * pixelsX / 4.5, 0.2, 3.0);
    std::ostringstream plot;
    plot << std::setprecision(6) << "set title '" << label << " at t = " << time.name << " s' noenhanced\n"
         << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel '" << (top ? "z" : "y") << " [m]'\n"
         << "set palette defined (0 '#30123b', 0.25 '#4686fb', 0.5 '#1ae4b6', 0.75 '#faba39', 1 '#7a0403')\n"
         << "set cblabel '" << labelAndUnit << "' noenhanced\n";
    if (o.range) plot << "set cbrange [" << o.range->first << ":" << o.range->second << "]\n";
    plot << "set xrange [" << lo[h] - cloud.dx << ":" << hi[h] + cloud.dx << "]\n"
         << "set yrange [" << lo[v] - cloud.dx << ":" << hi[v] + cloud.dx << "]\n"
         << "plot " << gnuplotQuoted(dat) << " using 1:2:3 with points pt 7 ps " << pointSize << " lc palette notitle";
    if (!o.overlay.empty()) plot << ", \\\n     " << gnuplotQuoted(o.overlay) << " using 1:2 with lines lw 2 lc rgb 'black' title 'overlay'";
    plot << "\n";
    std::string why;
    const auto png = dir / (label + "_" + time.name + ".png");
    if (renderGnuplotPng(png, plot.str(), why, pixelsX, pixelsY)) log << "Time " << time.name << ": wrote " << png.string() << "\n";
    else log << "Time " << time.name << ": no figure: " << why << "\n";
}

} // namespace periSlide
