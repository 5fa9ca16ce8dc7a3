#pragma once
// PNG figures made with gnuplot (a Debian package): the caller gives the plot commands and the
// data files it wrote; gnuplot renders to a temporary PNG that is renamed into place, so a figure
// is never half-written. The gnuplot script is kept next to the PNG so that users can restyle it:
// `gnuplot NAME.gp` in that folder redraws NAME.png (its data files named relative to the folder).

#include <filesystem>
#include <string>

namespace periSlide {

/// Render `commands` (gnuplot, without `set terminal`/`set output`) to `png`, width x height
/// pixels. Writes `png` with extension .gp beside it; quoted paths of existing files in `commands`
/// are written there relative to its folder. Returns false (and says why in `why`) when
/// gnuplot is missing or fails; the data and script stay.
bool renderGnuplotPng(const std::filesystem::path& png, const std::string& commands, std::string& why, int width = 900,
                      int height = 600);

/// Whether gnuplot is on PATH (asked once per process).
bool gnuplotAvailable();

/// A path quoted for a gnuplot script.
std::string gnuplotQuoted(const std::filesystem::path& p);

} // namespace periSlide
