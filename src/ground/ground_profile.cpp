#include "ground/ground_profile.h"

#include <algorithm>
#include <cmath>

namespace ridersim::ground {

namespace {

/// The profile's value at x: linear between points, constant beyond the ends (0 if there are none).
double valueAt(const std::vector<ProfilePoint>& p, double x) {
  if (p.empty()) return 0;
  if (x <= p.front().x) return p.front().value;
  if (x >= p.back().x) return p.back().value;
  const auto next = std::upper_bound(p.begin(), p.end(), x, [](double v, const ProfilePoint& q) { return v < q.x; });
  const ProfilePoint& b = *next;
  const ProfilePoint& a = *(next - 1);
  return a.value + (b.value - a.value) * (x - a.x) / (b.x - a.x);
}

/// d/dx of valueAt (0 beyond the ends).
double slopeAt(const std::vector<ProfilePoint>& p, double x) {
  if (p.size() < 2 || x <= p.front().x || x >= p.back().x) return 0;
  const auto next = std::upper_bound(p.begin(), p.end(), x, [](double v, const ProfilePoint& q) { return v < q.x; });
  return (next->value - (next - 1)->value) / (next->x - (next - 1)->x);
}

/// ∫ from the first point to x of the profile, with `atPoints` the integral at each point.
double integralAt(const std::vector<ProfilePoint>& p, const std::vector<double>& atPoints, double x) {
  if (p.empty()) return 0;
  if (x <= p.front().x) return p.front().value * (x - p.front().x);
  if (x >= p.back().x) return atPoints.back() + p.back().value * (x - p.back().x);
  const auto next = std::upper_bound(p.begin(), p.end(), x, [](double v, const ProfilePoint& q) { return v < q.x; });
  const std::size_t i = static_cast<std::size_t>(next - p.begin()) - 1;
  const double t = x - p[i].x, length = p[i + 1].x - p[i].x;
  return atPoints[i] + p[i].value * t + (p[i + 1].value - p[i].value) * t * t / (2 * length);
}

bool within(double v, double lo, double hi) { return v >= lo && v <= hi; }

}  // namespace

GroundProfile::GroundProfile(GroundSpec spec) : spec_(std::move(spec)), flat_(spec_.flat()) {
  const std::vector<ProfilePoint>& g = spec_.grade;
  gradeHeights_.assign(g.size(), 0.0);
  for (std::size_t i = 1; i < g.size(); ++i)
    gradeHeights_[i] = gradeHeights_[i - 1] + 0.5 * (g[i - 1].value + g[i].value) * (g[i].x - g[i - 1].x);
  // H(0) = 0: the vehicle starts at the height of Ground's origin.
  heightAtOrigin_ = integralAt(g, gradeHeights_, 0.0);
  for (const HeightFeature& f : spec_.features) {
    if (f.shape == HeightFeature::Shape::Bump) continue;  // smooth
    const double c = std::cos(f.angle), sn = std::sin(f.angle);
    // The line d = at: x·cos - z·sin = x0·cos + at.
    auto add = [&](double at, bool sharp) { edges_.push_back({c, sn, f.x * c + at, f.z0, f.z1, sharp}); };
    add(0, f.entryRun == 0);
    if (f.entryRun > 0) add(f.entryRun, false);
    if (f.shape == HeightFeature::Shape::Pothole) {
      if (f.exitRun > 0) add(f.length - f.exitRun, false);
      add(f.length, f.exitRun == 0);
    }
  }
}

bool GroundProfile::hasSharpEdge() const {
  return std::any_of(edges_.begin(), edges_.end(), [](const Edge& e) { return e.sharp; });
}

double GroundProfile::smoothHeight(double x, double z) const {
  const double H = integralAt(spec_.grade, gradeHeights_, x) - heightAtOrigin_;
  return H + valueAt(spec_.crossSlope, x) * z;
}

GroundProfile::FeatureLevel GroundProfile::featureLevel(int k, double x, double z, GroundPoint sideOf) const {
  const HeightFeature& f = spec_.features[static_cast<std::size_t>(k)];
  if (!within(z, f.z0, f.z1)) return {};
  const double d = f.distance(x, z), ref = f.distance(sideOf.x, sideOf.z);
  // A ramp from 0 at d = from to `height` at d = to (or back), continued as its plane.
  auto ramp = [&](double from, double to) {
    const double slope = f.height / (to - from);
    return FeatureLevel{slope * (d - from), slope};
  };
  switch (f.shape) {
    case HeightFeature::Shape::Step:
      if (ref < 0) return {};
      if (f.entryRun > 0 && ref <= f.entryRun) return ramp(0, f.entryRun);
      return {f.height, 0};
    case HeightFeature::Shape::Pothole:
      if (!within(ref, 0, f.length)) return {};
      if (f.entryRun > 0 && ref <= f.entryRun) return ramp(0, f.entryRun);
      if (f.exitRun > 0 && ref >= f.length - f.exitRun) return ramp(f.length, f.length - f.exitRun);
      return {f.height, 0};
    case HeightFeature::Shape::Bump: {
      if (!within(d, 0, f.length)) return {};
      const double phase = 2 * SimTK::Pi * d / f.length;
      return {0.5 * f.height * (1 - std::cos(phase)), f.height * SimTK::Pi / f.length * std::sin(phase)};
    }
  }
  return {};
}

double GroundProfile::height(double x, double z, std::optional<GroundPoint> sideOf) const {
  if (flat_) return 0;
  double h = smoothHeight(x, z);
  for (std::size_t k = 0; k < spec_.features.size(); ++k)
    h += featureLevel(static_cast<int>(k), x, z, sideOf.value_or(GroundPoint{x, z})).height;
  return h;
}

double GroundProfile::grade(double x) const { return valueAt(spec_.grade, x); }

double GroundProfile::crossSlope(double x) const { return valueAt(spec_.crossSlope, x); }

SurfacePlane GroundProfile::plane(double x, double z, std::optional<GroundPoint> sideOf) const {
  SurfacePlane p;
  p.point = SimTK::Vec3(x, height(x, z, sideOf), z);
  if (flat_) return p;
  // h = H(x) + c(x)·z + features(d): dh/dx = g(x) + c'(x)·z + features'·cos, dh/dz = c(x) - features'·sin.
  double dhdx = valueAt(spec_.grade, x) + slopeAt(spec_.crossSlope, x) * z;
  double dhdz = valueAt(spec_.crossSlope, x);
  for (std::size_t k = 0; k < spec_.features.size(); ++k) {
    const double slope = featureLevel(static_cast<int>(k), x, z, sideOf.value_or(GroundPoint{x, z})).slope;
    const double angle = spec_.features[k].angle;
    dhdx += slope * std::cos(angle);
    dhdz -= slope * std::sin(angle);
  }
  const SimTK::Vec3 n(-dhdx, 1, -dhdz);
  p.normal = n / n.norm();
  return p;
}

int GroundProfile::zoneAt(double x, double z) const {
  for (std::size_t i = 0; i < spec_.frictionZones.size(); ++i) {
    const FrictionZone& f = spec_.frictionZones[i];
    if (within(x, f.x0, f.x1) && within(z, f.z0, f.z1)) return static_cast<int>(i);
  }
  return -1;
}

std::vector<Edge> GroundProfile::edgesNear(double x, double z, double radius) const {
  std::vector<Edge> out;
  for (const Edge& e : edges_)
    if (std::abs(e.distance(x, z)) <= radius) out.push_back(e);
  return out;
}

}  // namespace ridersim::ground
