#pragma once
// The results of a study as its runner hands them over: one member per finished sub-case, with
// the levels of the study's factors (as text, the way the study dictionary writes them) and the
// scalars its post-processing gave.

#include <map>
#include <string>
#include <vector>

namespace periSlide {

struct StudyMember {
    std::string name;                              // e.g. "cohesionField3-groundMotionRSN1"
    std::string group;                             // "" when the study has no groups
    std::map<std::string, std::string> factors;    // factor name -> value as text ("0.3", "RSN1063", "7")
    std::map<std::string, double> scalars;         // finalRunout, peakRunout, finalTime, nParticles, ...
};

struct StudyResults {
    std::vector<StudyMember> members;              // only finished members, in the study's order
};

} // namespace periSlide
