#include "groundMotion/GroundMotionPreparer.hpp"

#include "core/Dictionary.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/PulseClassifier.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

GroundMotionPreparer::GroundMotionPreparer(const Dictionary& dict, const Case& c)
{
    direction_ = dict.get<Vector3>("direction");
    if (direction_.norm() < 1e-12) throw InputError(dict.entry("direction").where, "direction must not be zero");
    auto fromControlDict = [&](const std::string& key) { return c.controlDict().get<double>(key); };
    if (dict.found("processing")) processing_ = ProcessingSettings::read(dict.subDict("processing"), fromControlDict);
    if (dict.found("analysis")) {
        const Dictionary& a = dict.subDict("analysis");
        analysis_.damping = a.getOrDefault<double>("damping", 0.05, Range::inRange(0, 1).openAbove().meaning("(a ratio, e.g. 0.05)"));
        if (a.found("periods")) {
            const auto p = a.get<std::vector<double>>("periods");
            if (p.size() != 3 || !(p[0] > 0) || !(p[1] > p[0]) || !(p[2] >= 2) || p[2] != std::floor(p[2]))
                throw InputError(a.entry("periods").where,
                                 "periods must be (first last count) with 0 < first < last (s) and a whole count >= 2, e.g. (0.01 10 100)");
            analysis_.periods = logSpacedPeriods(p[0], p[1], static_cast<int>(p[2]));
        }
        analysis_.pulseIdentification = a.getOrDefault<bool>("pulseIdentification", true);
        plot_ = a.getOrDefault<bool>("plot", true);
    }
    if (c.hasControlDict()) window_ = shakingWindow(c.controlDict());
}

PreparedGroundMotion GroundMotionPreparer::prepare(LoadedMotion motion) const
{
    return prepareGroundMotion(std::move(motion), processing_, direction_);
}

std::string GroundMotionPreparer::write(const PreparedGroundMotion& p, const std::filesystem::path& tableFile,
                                        const std::filesystem::path& outFolder, std::ostream& log) const
{
    p.table.write(tableFile);
    log << "    wrote " << tableFile.string() << " (" << p.table.times().size() << " rows, dt " << p.processed.dt
        << " s, to t = " << p.table.endTime() << " s; shaking ends at " << p.endOfShaking << " s)\n";
    if (window_) {
        const std::string cut = motionCutWarning(*window_, p.table, p.endOfShaking);
        if (!cut.empty()) log << cut << '\n';
        else
            log << "    applied whole by the run: stage '" << window_->stage << "' from t = " << window_->start << " s, the shaking to t = "
                << window_->start + p.endOfShaking << " s, before " << window_->end << " s (" << window_->endReason << ")\n";
    }
    // The pulse class of the motion as read (before processing and scaling: independent of targetPGA).
    GroundMotionAnalysis an = analyseGroundMotion(p.processed, analysis_, &p.source.acceleration);
    if (!p.source.orientationPartner.empty() && analysis_.pulseIdentification) {
        // Pulse orientation of the as-read pair (the record and its other horizontal component).
        const Accelerogram& a1 = p.source.acceleration; // the record as read, in m/s^2
        const Accelerogram a2 = toAccelerogram(readGroundMotionFile(p.source.orientationPartner));
        if (std::abs(a1.dt - a2.dt) > 1e-12 * a1.dt)
            throw InputError(p.source.orientationPartnerWhere, "orientationPartner " + p.source.orientationPartner.string() +
                                                                   " has another time step (" + std::to_string(a2.dt) + " s) than the record (" +
                                                                   std::to_string(a1.dt) + " s)");
        const std::size_t n = std::min(a1.size(), a2.size());
        auto v1 = integrateTrapezoidal(a1.values, a1.dt), v2 = integrateTrapezoidal(a2.values, a2.dt);
        v1.resize(n);
        v2.resize(n);
        an.orientedPulse = classifyPulseInStrongestOrientation(v1, v2, a1.dt);
        an.orientationPartner = p.source.orientationPartner.filename().string();
        log << "    pulse in the strongest orientation (" << std::round(an.orientedPulse->angleDeg) << " deg towards "
            << an.orientationPartner << "): " << toString(an.orientedPulse->classification.pulseClass) << ", PI "
            << an.orientedPulse->classification.pulseIndicator << ", Tp " << an.orientedPulse->classification.pulsePeriod
            << " s\n";
    }
    writeGroundMotionOutputs(outFolder, p.processed, an, p.source.name, p.table.description, p.endOfShaking);
    log << "    wrote " << outFolder.string() << "/{timeHistory,responseSpectrum,fourierSpectrum,summary"
        << (an.pulse ? ",pulseDecomposition" : "") << "}\n";
    if (plot_) {
        std::string message;
        const bool synthetic = p.source.record.format == "synthetic";
        const std::string title = p.source.name + (synthetic ? " (synthetic)" : ": " + p.source.record.label());
        const bool ok = plotGroundMotion(outFolder, title, analysis_.damping, message);
        log << "    " << (ok ? "wrote " : "no figure: ") << message << '\n';
    }
    const std::string line = infoLine(p.source.name, p.source.record, p.processed, an);
    log << "    " << line << '\n';
    return line;
}

} // namespace periSlide
