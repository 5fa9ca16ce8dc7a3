#pragma once
// The shaking of the base, chosen by name in system/controlDict (read when a stage has
// groundMotion true):
//
//     baseExcitation { type uniform; file "constant/groundMotion"; }   // the default without the key
//     baseExcitation { type components; files ("constant/groundMotionX" "constant/groundMotionY"); }
//
// The solver runs in the frame of the moving base: every particle feels the body force per unit
// mass -a_b(tau), a_b the base acceleration at tau, the time since the start of the shaking stage
// (SolverSettings.hpp). A base excitation gives that term; a new kind of shaking (more components,
// a motion from a table of vectors, ...) is one new .cpp file with
//
//     const bool registered2 = BaseExcitationRegistry<2>::add("name", "one line", make<2>);   // and <3>
//
// make<Dim>(const Dictionary& d, const Case& c) returning a std::unique_ptr<BaseExcitation<Dim>>
// (d: the baseExcitation dictionary).

#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/TimeSeriesTable.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace periSlide {

template <int Dim> class BaseExcitation {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    virtual ~BaseExcitation() = default;
    /// body += -a_b(tau): the body force per unit mass of the frame of the moving base (m/s^2).
    /// (Added in place so that the uniform record gives the very operations the solver always did.)
    virtual void addFrameAcceleration(double tau, Vec& body) const = 0;
    /// The record time of the last non-zero acceleration (s): the solver warns when a stage cuts it.
    virtual double duration() const = 0;
    /// What pdFoam's log says of it on reading (one or more lines, each indented by the caller's
    /// first; no trailing newline).
    virtual std::string describe() const = 0;
};

template <int Dim> using BaseExcitationRegistry = Registry<BaseExcitation<Dim>, const Dictionary&, const Case&>;
extern template class Registry<BaseExcitation<2>, const Dictionary&, const Case&>; // tables in BaseExcitation.cpp
extern template class Registry<BaseExcitation<3>, const Dictionary&, const Case&>;

/// The excitation of controlDict's baseExcitation dictionary, or `uniform` from constant/groundMotion
/// without one.
template <int Dim> std::unique_ptr<BaseExcitation<Dim>> readBaseExcitation(const Dictionary& controlDict, const Case& c);

/// The record time of the last non-zero value of a table (its end when it ends in non-zeros): a
/// prepared table may go on in zeros (prepareGroundMotion pads it).
double lastNonZeroTime(const TimeSeriesTable& table);

} // namespace periSlide
