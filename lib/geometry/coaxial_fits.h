// Fits read from a STEP B-rep: a part's outer cylinder (a shaft, a screw's shank) inside a
// coaxial inner cylinder of another part (a bore, a hole, a nut's thread) over some length.
// The radii say what kind of fit the designer modelled: interference (the shaft is larger than
// the bore: a press fit, or a thread modelled at its major diameter in a hole at its minor one),
// nominal (equal: a thread or a fit at its nominal size) or clearance (a screw through a clearance
// hole). Evidence for joint inference (geometry/joints.h), never for the exact checks or blocking.
//
// The B-rep is floating point, so "coaxial" and "equal radius" need a tolerance: one micron
// (kFitTolerance, in the assembly's units, mm for STEP), below any fit a designer states (an
// H7/g6 fit on a 10 mm bore is 5 to 29 microns) and far above the noise of composed placements.
// Beyond the seeds: none of the three papers reads fits from the B-rep.
#pragma once

#include "model/assembly.h"

#include <array>
#include <string>
#include <vector>

namespace apart {

inline constexpr double kFitTolerance = 1e-3;

enum class FitKind { interference, nominal, clearance };
const char* to_string(FitKind kind);

struct CoaxialFit {
  size_t shaft = 0, bore = 0;        // part indices: `shaft`'s outer cylinder sits in `bore`'s hole
  double shaft_radius = 0, bore_radius = 0;
  double length = 0;                 // axial length over which they face each other
  std::array<double, 3> origin{}, axis{};  // the shaft cylinder's axis: a point and the unit direction
  double from = 0, to = 0;           // where they face each other: origin + t * axis, t in [from, to]
  FitKind kind = FitKind::nominal;
};

// Every fit between two parts' cylinders (Part::cylinders), the tightest per (shaft, bore) pair:
// largest interference first, then the longest. A clearance fit counts up to a gap of half the
// shaft's radius and an interference up to 30 % of it (beyond those the two are coaxial but do
// not fit each other). Ordered by (shaft, bore).
std::vector<CoaxialFit> coaxial_fits(const Assembly& assembly);

// Where a point is along the fit's axis (the t of origin + t * axis), how far it is from that
// axis, and whether a cylinder lies on it (parallel, its axis point within kFitTolerance of the
// line: the test coaxial_fits pairs cylinders by).
double along_axis(const CoaxialFit& fit, const std::array<double, 3>& p);
double from_axis(const CoaxialFit& fit, const std::array<double, 3>& p);
bool on_axis(const CoaxialFit& fit, const CadCylinder& cylinder);

// "'screw-1' (radius 1.5) in a radius 1.25 bore of 'plate' over 4 mm: interference 0.25 mm"
std::string describe(const CoaxialFit& fit, const Assembly& assembly);

}  // namespace apart
