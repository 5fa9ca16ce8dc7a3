#pragma once
// prepareGroundMotion's work on one motion, from prepareGroundMotionDict: the direction, the
// processing (GroundMotionProcessing.hpp) and the analysis settings; a loaded motion prepared
// into the solver's table and written with its outputs (the table, postProcessing/groundMotion/:
// histories, intensity measures, spectra, pulse class, figure), and a warning where the case's
// run would cut it (ShakingWindow.hpp).
//
//     direction   (1 0 0);
//     processing  { ... }                       // GroundMotionProcessing.hpp
//     analysis    { damping 0.05; periods (0.01 10 100); pulseIdentification true; plot true; }

#include "core/Case.hpp"
#include "groundMotion/GroundMotionPreparation.hpp"
#include "groundMotion/GroundMotionReport.hpp"
#include "groundMotion/ShakingWindow.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace periSlide {

class GroundMotionPreparer {
public:
    /// The settings of `dict` (prepareGroundMotionDict); the shaking window of c's controlDict, if any.
    GroundMotionPreparer(const Dictionary& dict, const Case& c);

    /// The motion processed into the solver's table (along the direction).
    PreparedGroundMotion prepare(LoadedMotion motion) const;
    /// The table into tableFile, the analysis into outFolder, each reported on `log`; returns the
    /// motion's info line (infoHeader()'s columns).
    std::string write(const PreparedGroundMotion& p, const std::filesystem::path& tableFile, const std::filesystem::path& outFolder,
                      std::ostream& log) const;

private:
    Vector3 direction_ = Vector3::UnitX();
    ProcessingSettings processing_;
    AnalysisSettings analysis_;
    bool plot_ = true;
    std::optional<ShakingWindow> window_; // the run that will apply the motion (system/controlDict, if any)
};

} // namespace periSlide
