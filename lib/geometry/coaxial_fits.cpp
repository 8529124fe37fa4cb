#include "geometry/coaxial_fits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace apart {
namespace {

using V = std::array<double, 3>;
V minus(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(const V& a) { return std::sqrt(dot(a, a)); }

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// How tight a fit is, for choosing one per pair: interference ranks above nominal above clearance,
// and within a kind the larger interference (smaller gap), then the longer.
bool tighter(const CoaxialFit& a, const CoaxialFit& b) {
  const double da = a.shaft_radius - a.bore_radius, db = b.shaft_radius - b.bore_radius;
  if (a.kind != b.kind) return a.kind < b.kind;
  if (a.kind != FitKind::nominal && da != db) return da > db;
  return a.length > b.length;
}

// The cylinder lies on the line origin + t * axis: parallel to within the tolerance over `length`,
// its axis point within the tolerance of the line.
bool coaxial(const V& origin, const V& axis, double length, const CadCylinder& c) {
  return norm(cross(axis, c.axis)) <= kFitTolerance / std::max(1.0, length) && norm(cross(minus(c.origin, origin), axis)) <= kFitTolerance;
}

}  // namespace

double along_axis(const CoaxialFit& fit, const std::array<double, 3>& p) { return dot(minus(p, fit.origin), fit.axis); }
double from_axis(const CoaxialFit& fit, const std::array<double, 3>& p) { return norm(cross(minus(p, fit.origin), fit.axis)); }
bool on_axis(const CoaxialFit& fit, const CadCylinder& c) { return coaxial(fit.origin, fit.axis, fit.to - fit.from, c); }

const char* to_string(FitKind kind) {
  switch (kind) {
    case FitKind::interference: return "interference";
    case FitKind::nominal: return "nominal";
    case FitKind::clearance: return "clearance";
  }
  return "?";
}

std::vector<CoaxialFit> coaxial_fits(const Assembly& assembly) {
  std::map<std::pair<size_t, size_t>, CoaxialFit> best;
  const size_t n = assembly.parts.size();
  for (size_t s = 0; s < n; ++s)
    for (const CadCylinder& shaft : assembly.parts[s].cylinders) {
      if (!shaft.outer) continue;
      for (size_t b = 0; b < n; ++b) {
        if (b == s) continue;
        for (const CadCylinder& bore : assembly.parts[b].cylinders) {
          if (bore.outer) continue;
          if (!coaxial(shaft.origin, shaft.axis, shaft.to - shaft.from, bore)) continue;
          const V offset = minus(bore.origin, shaft.origin);
          const double difference = shaft.radius - bore.radius;
          FitKind kind = std::abs(difference) <= kFitTolerance ? FitKind::nominal
                         : difference > 0                       ? FitKind::interference
                                                                : FitKind::clearance;
          if (kind == FitKind::interference && difference > 0.3 * shaft.radius) continue;
          if (kind == FitKind::clearance && -difference > 0.5 * shaft.radius) continue;
          // The bore's extent on the shaft's axis.
          const double at = dot(offset, shaft.axis), sense = dot(bore.axis, shaft.axis) > 0 ? 1 : -1;
          const double lo = at + std::min(sense * bore.from, sense * bore.to), hi = at + std::max(sense * bore.from, sense * bore.to);
          const double length = std::min(shaft.to, hi) - std::max(shaft.from, lo);
          if (length <= kFitTolerance) continue;
          CoaxialFit fit{s, b, shaft.radius, bore.radius, length, shaft.origin, shaft.axis,
                         std::max(shaft.from, lo), std::min(shaft.to, hi), kind};
          auto [it, inserted] = best.emplace(std::make_pair(s, b), fit);
          if (!inserted && tighter(fit, it->second)) it->second = fit;
        }
      }
    }
  std::vector<CoaxialFit> out;
  for (const auto& [key, fit] : best) out.push_back(fit);
  return out;
}

std::string describe(const CoaxialFit& fit, const Assembly& assembly) {
  const std::string& u = assembly.units;
  std::string text = "'" + assembly.parts[fit.shaft].name + "' (radius " + number(fit.shaft_radius) + " " + u + ") in a radius " +
                     number(fit.bore_radius) + " " + u + " bore of '" + assembly.parts[fit.bore].name + "' over " + number(fit.length) +
                     " " + u + ": " + to_string(fit.kind) + " fit";
  if (fit.kind == FitKind::interference) text += " by " + number(fit.shaft_radius - fit.bore_radius) + " " + u;
  if (fit.kind == FitKind::clearance) text += ", gap " + number(fit.bore_radius - fit.shaft_radius) + " " + u;
  return text;
}

}  // namespace apart
