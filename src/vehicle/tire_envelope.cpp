#include "vehicle/tire_envelope.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ridersim::vehicle {

namespace {

/// How far the ground's piece rises above the disk's lower rim at s: w(s) + sqrt(R² - s²) (concave
/// in s, so it is positive on one interval).
double rise(double radius, const SectionPiece& p, double s) {
  return p.height + p.slope * s + std::sqrt(std::max(0.0, radius * radius - s * s));
}

/// An antiderivative of sqrt(R² - s²).
double arcIntegral(double radius, double s) {
  const double r2 = radius * radius;
  return 0.5 * (s * std::sqrt(std::max(0.0, r2 - s * s)) + r2 * std::asin(std::clamp(s / radius, -1.0, 1.0)));
}

/// The interval of s over which the piece's line lies above the disk's lower rim (may be empty:
/// first > second).
std::pair<double, double> aboveRim(double radius, const SectionPiece& p) {
  // (h + b·s)² = R² - s² with h + b·s <= 0 (the lower rim): (1 + b²)s² + 2hb·s + h² - R² = 0.
  const double h = p.height, b = p.slope, a = 1 + b * b;
  const double disc = radius * radius * a - h * h;
  if (disc <= 0) return {1, -1};
  const double root = std::sqrt(disc);
  double lo = (-h * b - root) / a, hi = (-h * b + root) / a;
  // A root on the upper rim means the line rises above the centre there: the column reaches the
  // disk's side (the caller keeps the ground below the upper half).
  if (h + b * lo > 0) lo = -radius;
  if (h + b * hi > 0) hi = radius;
  return {std::max({lo, p.begin, -radius}), std::min({hi, p.end, radius})};
}

/// g(theta) = theta - sin(theta)·cos(theta), by its series where the difference cancels.
double segmentShape(double theta) {
  if (theta < 1e-2) {
    const double t2 = theta * theta;
    return theta * t2 * (2.0 / 3 - t2 * (2.0 / 15 - t2 * 4.0 / 315));
  }
  return theta - 0.5 * std::sin(2 * theta);
}

/// The face of a break inside the disk, from the rim up, as the rises of the pieces on either side at
/// s (each clamped at 0), and its middle w.
struct FaceInDisk {
  double before = 0, after = 0, middle = 0;
};

FaceInDisk faceAt(double radius, const SectionPiece& earlier, const SectionPiece& later, double s) {
  FaceInDisk f;
  f.before = std::max(0.0, rise(radius, earlier, s));
  f.after = std::max(0.0, rise(radius, later, s));
  f.middle = -std::sqrt(std::max(0.0, radius * radius - s * s)) + 0.5 * (f.before + f.after);
  return f;
}

/// The end of the disk's section beyond which a leaning break's wall passes, or nothing when the wall
/// crosses the disk. The break's s0 is where the face's line crosses the centre's height (w = 0), but
/// the wall is only there between the two levels, near the disk's bottom: along its lean the line is at
/// s0 - lean·w at height w. A wheel plane rolled and nearly parallel to the wall sees the wall's line
/// almost level (|lean| large, lean = (m·up)/(m·heading)), and then the wall, between the levels, lies
/// far outside the disk while s0 is inside it: the disk's lower part is all on one level. Moved by
/// the single step along the lean from s0 (below), the break landed in the middle of the contact patch
/// and cut it, and the face's gradient (its height / (m·heading)) made the contact 500 times the
/// spring's load: 2.7·10⁸ N on a wheel standing on the road (the one-sided drop at 1.7 m/s, 85 kg,
/// once the vehicle had fallen across the rim; src/driver/README.md, "Shoulders and ankles in the
/// feedback"). The wall's part that the disk can reach runs from the lower level (or the disk's
/// bottom, -R) up to the upper level; its middle's s is where the wall is.
std::optional<double> wallOutsideDisk(double radius, const SectionPiece& earlier, const SectionPiece& later,
                                      const SectionBreak& b) {
  const double hEarlier = earlier.height + earlier.slope * b.s, hLater = later.height + later.slope * b.s;
  const double middle = 0.5 * (std::max(std::min(hEarlier, hLater), -radius) + std::max(hEarlier, hLater));
  const double sWall = b.s - b.lean * middle;
  if (std::abs(sWall) < radius) return std::nullopt;
  return std::clamp(sWall, earlier.begin, later.end);
}

}  // namespace

DiskOverlap overlapOfDisk(double radius, const std::vector<SectionPiece>& piecesIn,
                          const std::vector<SectionBreak>& breaksIn) {
  std::vector<SectionPiece> pieces = piecesIn;
  std::vector<SectionBreak> breaks = breaksIn;
  for (std::size_t k = 0; k < breaks.size() && k + 1 < pieces.size(); ++k) {
    SectionBreak& b = breaks[k];
    if (b.kink) {
      // s = (h_later - h_earlier)/(b_earlier - b_later): exact, so the section is continuous there and
      // the break adds nothing to the area's gradient (the pieces' stretches carry all of it).
      const SectionPiece &earlier = pieces[k], &later = pieces[k + 1];
      const double bend = earlier.slope - later.slope;
      if (std::abs(bend) < 1e-9) continue;  // no kink in this plane: the break stays where it was cut
      b.s = std::clamp((later.height - earlier.height) / bend, earlier.begin, later.end);
      b.gradient = (later.heightGradient - earlier.heightGradient) / bend;
      pieces[k].end = pieces[k + 1].begin = b.s;
      continue;
    }
    if (b.lean == 0 || std::abs(b.s) >= radius) continue;
    const SectionPiece &earlier = pieces[k], &later = pieces[k + 1];
    if (const std::optional<double> end = wallOutsideDisk(radius, earlier, later, b)) {
      b.s = *end;
      b.gradient = SimTK::Vec3(0);  // held at the disk's end, whatever the centre does
      pieces[k].end = pieces[k + 1].begin = b.s;
      continue;
    }
    // s = s0 - lean·middle(s0, C): its gradient keeps the middle's dependence on the centre (through
    // the pieces' heights) and on s0 (the rim's and the lines' slopes there), so that the area's
    // gradient stays the exact one of the area computed.
    const FaceInDisk face = faceAt(radius, earlier, later, b.s);
    const double rimSlope = b.s / std::sqrt(radius * radius - b.s * b.s);
    double middleAlong = rimSlope;  // d(middle)/ds0
    SimTK::Vec3 middleGradient(0);  // d(middle)/dC at fixed s0
    for (const auto& [rise, piece] : {std::pair<double, const SectionPiece*>{face.before, &earlier}, {face.after, &later}})
      if (rise > 0) {
        middleAlong += 0.5 * (piece->slope - rimSlope);
        middleGradient += 0.5 * piece->heightGradient;
      }
    b.gradient = (1 - b.lean * middleAlong) * b.gradient - b.lean * middleGradient;
    b.s = std::clamp(b.s - b.lean * face.middle, earlier.begin, later.end);
    pieces[k].end = pieces[k + 1].begin = b.s;
  }
  DiskOverlap out;
  for (const SectionPiece& p : pieces) {
    const auto [lo, hi] = aboveRim(radius, p);
    if (hi <= lo) continue;
    const double area = p.height * (hi - lo) + 0.5 * p.slope * (hi * hi - lo * lo) + arcIntegral(radius, hi) -
                        arcIntegral(radius, lo);
    out.area += area;
    // Moving the centre moves the line against the disk by the height's gradient along the width
    // (the ends move too, but the integrand vanishes there).
    const double mid = 0.5 * (lo + hi);
    out.stretches.push_back({mid, p.height + p.slope * mid, (hi - lo) * p.heightGradient, lo, hi, area, false});
  }
  for (std::size_t k = 0; k < breaks.size() && k + 1 < pieces.size(); ++k) {
    const double s = breaks[k].s;
    if (breaks[k].kink || std::abs(s) >= radius) continue;
    // A break moving by ds hands the earlier piece's column at s, the face inside the disk, over to
    // the later piece.
    const FaceInDisk face = faceAt(radius, pieces[k], pieces[k + 1], s);
    if (face.before == face.after) continue;
    out.stretches.push_back({s, face.middle, (face.before - face.after) * breaks[k].gradient, s, s, 0, true});
    out.acrossBreak = true;
  }
  for (const OverlapStretch& stretch : out.stretches) out.gradient += stretch.gradient;
  out.area = std::max(0.0, out.area);
  return out;
}

std::vector<OverlapRegion> connectedParts(const DiskOverlap& overlap) {
  const std::vector<OverlapStretch>& stretches = overlap.stretches;
  std::vector<std::size_t> order(stretches.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // A piece's interval ends exactly where the next piece's or the face between them begins (the same
  // number), so touching is equality.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return stretches[a].begin < stretches[b].begin; });
  std::vector<OverlapRegion> parts;
  double reach = 0;
  for (std::size_t i : order) {
    const OverlapStretch& e = stretches[i];
    if (parts.empty() || e.begin > reach) {
      parts.emplace_back();
      reach = e.end;
    }
    OverlapRegion& part = parts.back();
    part.area += e.area;
    part.gradient += e.gradient;
    part.stretches.push_back(i);
    part.acrossBreak = part.acrossBreak || e.face;
    reach = std::max(reach, e.end);
  }
  for (OverlapRegion& part : parts) part.area = std::max(0.0, part.area);
  return parts;
}

double flatOverlapArea(double radius, double deflection) {
  if (deflection <= 0) return 0;
  const double theta = 2 * std::asin(std::min(1.0, std::sqrt(deflection / (2 * radius))));
  return radius * radius * segmentShape(theta);
}

EquivalentDeflection equivalentDeflection(double radius, double area) {
  if (area <= 0) return {};
  const double target = std::min(area / (radius * radius), SimTK::Pi);
  // g is increasing and convex on (0, pi/2]: Newton from the series' first term converges in a few
  // steps (the first overshoots to the right of the root, the rest approach it from there).
  double theta = std::min(std::cbrt(1.5 * target), SimTK::Pi);
  for (int i = 0; i < 30; ++i) {
    const double slope = 2 * std::sin(theta) * std::sin(theta);
    if (slope <= 0) break;
    const double step = (segmentShape(theta) - target) / slope;
    theta = std::clamp(theta - step, 0.0, SimTK::Pi);
    if (std::abs(step) <= 1e-15 * theta) break;
  }
  const double half = std::sin(0.5 * theta);
  return {2 * radius * half * half, 2 * radius * std::sin(theta)};
}

}  // namespace ridersim::vehicle
