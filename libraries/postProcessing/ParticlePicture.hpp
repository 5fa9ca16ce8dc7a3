#pragma once
// Pictures of particles coloured by one component of a field, at one time, drawn with gnuplot.

#include "core/Case.hpp"
#include "particles/ParticleCloud.hpp"

#include <optional>
#include <ostream>

namespace periSlide {

struct PictureOptions {
    std::string field = "D";
    std::string component = "x";      // x y z magnitude | xx xy xz yy yz zz | (scalars: ignored)
    bool referencePositions = false;
    std::filesystem::path overlay;    // optional (x y) lines drawn on top
    std::optional<std::pair<double, double>> range;
    // The region drawn (lower and upper corner; default: the particles' extent at that time).
    std::optional<std::pair<Vector3, Vector3>> frame;
    // 3D clouds. The plane drawn: side (x-y, the default, as in 2D) or top (x-z seen from +y, the
    // particles drawn from the lowest up, so that the picture shows the surface).
    std::string view = "side";
    // Only the particles whose reference coordinate along `axis` (0 x, 1 y, 2 z) lies within dx/2
    // of `value`: one layer of the lattice, e.g. the mid-width section of a 3D slope.
    struct Slice {
        int axis = 2;
        double value = 0;
    };
    std::optional<Slice> slice;
};

/// "AXIS:VALUE" (AXIS x, y or z) -> the slice; an Error says what is wrong.
PictureOptions::Slice parseSlice(const std::string& spec);

/// The particles a picture draws: all, or those of the slice (none selected is an Error naming the
/// slice and the cloud's range along its axis).
std::vector<std::size_t> slicedParticles(const ParticleCloud& cloud, const PictureOptions& options);

/// For pictures of several times that compare: the region that holds the particles at every one
/// of `times` and, unless `options` fixes it, the colour range of all their values; written into
/// the options returned.
PictureOptions commonPictureFrame(const Case& c, const ParticleCloud& cloud, const std::vector<TimeDirectory>& times,
                                  PictureOptions options);

/// The number of points of an overlay file: lines of x y (more columns, blank lines and # comments
/// allowed, as gnuplot reads them). A missing file, a line that is not two finite numbers and a
/// file without a point are an error naming the file and the line, before anything is drawn.
std::size_t checkOverlayFile(const std::filesystem::path& file);

/// "MIN:MAX" -> (MIN, MAX); an Error says what is wrong.
std::pair<double, double> parseColourRange(const std::string& spec);

/// The value of `component` of a field file's entries, one per particle.
std::vector<double> fieldComponent(const std::filesystem::path& file, const std::string& component);

/// Write postProcessing/plotParticles/<field>[_<component>][_top][_slice<A><value>]_<time>.{dat,gp,png};
/// the colour bar names the field's unit (core/FieldUnits). The .dat holds the two coordinates drawn.
void drawParticlePicture(const Case& c, const ParticleCloud& cloud, const TimeDirectory& time, const PictureOptions& options,
                         std::ostream& log);

} // namespace periSlide
