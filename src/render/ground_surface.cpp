#include "render/ground_surface.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/lights.h"

namespace ridersim::render {

namespace {

/// The field at one point.
struct FieldSample {
  double h = 0;
  int zone = -1;
};

/// Where a segment of the plane crosses a sharp edge or a zone boundary: at parameter t in [0, 1]
/// from its start, with the field just before (lo) and just after (hi).
struct Crossing {
  double t = 0;
  FieldSample lo, hi;
  bool wall = false;  ///< a height jump (a vertical face), not only a change of zone
};

/// A point of the plane (x, z) and its drawn height.
struct SurfacePoint {
  double x = 0, z = 0, h = 0;
  SimTK::Vec3 at(double lift = 0) const { return {x, h + lift, z}; }
};

class SurfaceBuilder {
 public:
  SurfaceBuilder(const SurfaceField& field, const RenderStyle& style, const SurfaceSampling& sampling,
                 GroundSurface& out)
      : field_(field), style_(style), s_(sampling), out_(out) {
    const SimTK::Vec3 key = style.lightDirection.normalize();
    key_ = key;
    fill_ = fillDirection(key).normalize();
    flatLight_ = lightOn(SimTK::Vec3(0, 1, 0));
  }

  FieldSample at(double x, double z) const { return {field_.height(x, z), field_.zone ? field_.zone(x, z) : -1}; }

  /// A grid cell of side `size` at corner (x0, z0), `depth` halvings below the grid.
  void cell(double x0, double z0, double size, int depth) {
    if (depth < s_.maxDepth && needsRefinement(x0, z0, size)) {
      const double half = size / 2;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) cell(x0 + i * half, z0 + j * half, half, depth + 1);
      return;
    }
    leaf(x0, z0, size, depth == s_.maxDepth);
  }

  /// A grid line from (x0, z0) to (x1, z1), draped over the surface, into `lines`.
  void drape(double x0, double z0, double x1, double z1, int depth, std::vector<SimTK::Vec3>& lines) const {
    const FieldSample a = at(x0, z0), b = at(x1, z1);
    const FieldSample m = at(0.5 * (x0 + x1), 0.5 * (z0 + z1));
    if (depth < s_.maxDepth && (std::abs(m.h - 0.5 * (a.h + b.h)) > s_.tolerance)) {
      drape(x0, z0, 0.5 * (x0 + x1), 0.5 * (z0 + z1), depth + 1, lines);
      drape(0.5 * (x0 + x1), 0.5 * (z0 + z1), x1, z1, depth + 1, lines);
      return;
    }
    const SurfacePoint p{x0, z0, a.h}, q{x1, z1, b.h};
    const std::optional<Crossing> c = depth == s_.maxDepth ? crossing(p, q, a, b) : std::nullopt;
    if (!c || !c->wall) return segment(p, q, lines);
    const double x = x0 + c->t * (x1 - x0), z = z0 + c->t * (z1 - z0);
    const SurfacePoint below{x, z, c->lo.h}, above{x, z, c->hi.h};
    segment(p, below, lines);
    segment(below, above, lines);
    segment(above, q, lines);
  }

 private:
  /// Whether a cell's sides or centre stray from its corners' interpolation, or its samples' zones differ.
  bool needsRefinement(double x0, double z0, double size) const {
    std::array<FieldSample, 9> f;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[3 * i + j] = at(x0 + 0.5 * i * size, z0 + 0.5 * j * size);
    for (const FieldSample& g : f)
      if (g.zone != f[0].zone) return true;
    const auto strays = [&](int mid, int a, int b) { return std::abs(f[mid].h - 0.5 * (f[a].h + f[b].h)) > s_.tolerance; };
    return strays(1, 0, 2) || strays(7, 6, 8) || strays(3, 0, 6) || strays(5, 2, 8) ||
           std::abs(f[4].h - 0.25 * (f[0].h + f[2].h + f[6].h + f[8].h)) > s_.tolerance;
  }

  /// The sharp edge or zone boundary on the segment p -> q, located by bisection, if there is one.
  std::optional<Crossing> crossing(const SurfacePoint& p, const SurfacePoint& q, FieldSample a, FieldSample b) const {
    if (a.zone == b.zone && std::abs(b.h - a.h) <= s_.minJump) return std::nullopt;
    const double length = std::hypot(q.x - p.x, q.z - p.z);
    double lo = 0, hi = 1;
    while ((hi - lo) * length > s_.edgeWidth) {
      const double mid = 0.5 * (lo + hi);
      const FieldSample m = at(p.x + mid * (q.x - p.x), p.z + mid * (q.z - p.z));
      // Follow the zone change if there is one, else the larger jump: a sharp edge keeps its whole
      // height in one half, a smooth slope splits it.
      const bool left = a.zone != b.zone ? m.zone != a.zone : std::abs(m.h - a.h) >= std::abs(b.h - m.h);
      if (left) {
        hi = mid;
        b = m;
      } else {
        lo = mid;
        a = m;
      }
    }
    const bool wall = std::abs(b.h - a.h) > s_.minJump;
    if (!wall && a.zone == b.zone) return std::nullopt;
    return Crossing{0.5 * (lo + hi), a, b, wall};
  }

  /// A cell drawn as it is, or cut along the one edge that crosses it (finest cells only).
  void leaf(double x0, double z0, double size, bool finest) {
    const std::array<std::pair<double, double>, 4> xz{{{x0, z0}, {x0 + size, z0}, {x0 + size, z0 + size}, {x0, z0 + size}}};
    std::array<FieldSample, 4> f;
    std::array<SurfacePoint, 4> c;
    for (int k = 0; k < 4; ++k) {
      f[k] = at(xz[k].first, xz[k].second);
      c[k] = {xz[k].first, xz[k].second, f[k].h};
    }
    std::array<std::optional<Crossing>, 4> cross;
    int count = 0;
    if (finest)
      for (int k = 0; k < 4; ++k) count += (cross[k] = crossing(c[k], c[(k + 1) % 4], f[k], f[(k + 1) % 4])).has_value();
    if (count != 2) {
      const int zone = at(x0 + size / 2, z0 + size / 2).zone;
      polygon({c[0], c[1], c[2], c[3]}, zone);
      return;
    }
    int i = 0;
    while (!cross[i]) ++i;
    int j = i + 1;
    while (!cross[j]) ++j;
    const auto point = [&](int side, double h) {
      const double t = cross[side]->t;
      const SurfacePoint& a = c[side];
      const SurfacePoint& b = c[(side + 1) % 4];
      return SurfacePoint{a.x + t * (b.x - a.x), a.z + t * (b.z - a.z), h};
    };
    // Polygon A runs from the crossing on side i through corners i+1..j to the one on side j; B is the
    // rest. Each takes the field on its own side of the crossings.
    std::vector<SurfacePoint> a{point(i, cross[i]->hi.h)}, b{point(j, cross[j]->hi.h)};
    for (int k = i + 1; k <= j; ++k) a.push_back(c[k]);
    a.push_back(point(j, cross[j]->lo.h));
    for (int k = j + 1; k <= i + 4; ++k) b.push_back(c[k % 4]);
    b.push_back(point(i, cross[i]->lo.h));
    polygon(a, cross[i]->hi.zone);
    polygon(b, cross[i]->lo.zone);
    if (cross[i]->wall || cross[j]->wall) {
      const bool aHigher = a.front().h + a.back().h > b.front().h + b.back().h;
      const std::vector<SurfacePoint>& lower = aHigher ? b : a;
      wall(a.front(), a.back(), b.back(), b.front(), centroid(lower), aHigher ? cross[i]->lo.zone : cross[i]->hi.zone);
    }
  }

  /// The vertical face between the crossings P and Q, at heights on side A (pa, qa) and B (pb, qb),
  /// facing the lower side (toward `lowerPoint`) in that side's colour, and its outlines.
  void wall(const SurfacePoint& pa, const SurfacePoint& qa, const SurfacePoint& pb, const SurfacePoint& qb,
            const SimTK::Vec3& lowerPoint, int lowerZone) {
    ++out_.edgeCells;
    SimTK::Vec3 n(-(qa.z - pa.z), 0, qa.x - pa.x);  // horizontal, perpendicular to PQ
    n = n / std::max(n.norm(), 1e-300);
    if (SimTK::dot(n, lowerPoint - pa.at()) < 0) n = -n;
    const SimTK::Vec3 colour = shaded(zoneColour(lowerZone), n);
    triangle(pa.at(), qa.at(), qb.at(), colour);
    triangle(pa.at(), qb.at(), pb.at(), colour);
    // Above the grid lines, which can run along the same edge and would otherwise fight them for depth.
    for (const SurfacePoint* e : {&pa, &qa, &pb, &qb}) out_.edgeLines.push_back(e->at(3 * s_.lineLift));
  }

  static SimTK::Vec3 centroid(const std::vector<SurfacePoint>& p) {
    SimTK::Vec3 sum(0);
    for (const SurfacePoint& q : p) sum += q.at();
    return sum / static_cast<double>(p.size());
  }

  /// A convex polygon of the surface, fanned into flat-shaded triangles.
  void polygon(const std::vector<SurfacePoint>& p, int zone) {
    const SimTK::Vec3 base = zoneColour(zone);
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      const SimTK::Vec3 a = p[0].at(), b = p[k].at(), c = p[k + 1].at();
      SimTK::Vec3 n = (b - a) % (c - a);
      const double length = n.norm();
      if (length < 1e-14) continue;  // a sliver at a cell's corner: nothing to see
      n = n / length;
      if (n[1] < 0) n = -n;
      triangle(a, b, c, shaded(base, n));
    }
  }

  void triangle(const SimTK::Vec3& a, const SimTK::Vec3& b, const SimTK::Vec3& c, const SimTK::Vec3& colour) {
    for (const SimTK::Vec3* v : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) {
        out_.positions.push_back(static_cast<float>((*v)[k]));
        out_.colors.push_back(static_cast<float>(colour[k]));
      }
  }

  void segment(const SurfacePoint& p, const SurfacePoint& q, std::vector<SimTK::Vec3>& lines) const {
    lines.push_back(p.at(s_.lineLift));
    lines.push_back(q.at(s_.lineLift));
  }

  SimTK::Vec3 zoneColour(int zone) const {
    if (zone < 0 || style_.zoneColors.empty()) return style_.groundColor;
    return style_.zoneColors[static_cast<std::size_t>(zone) % style_.zoneColors.size()];
  }

  /// Diffuse light on a face of normal n, as the fixed-function lights give it.
  double lightOn(const SimTK::Vec3& n) const {
    return kAmbient + kKeyDiffuse * std::max(0.0, SimTK::dot(n, key_)) + kFillDiffuse * std::max(0.0, SimTK::dot(n, fill_));
  }

  /// `base` shaded for normal n relative to a flat face, which keeps `base` exactly.
  SimTK::Vec3 shaded(const SimTK::Vec3& base, const SimTK::Vec3& n) const {
    const double s = lightOn(n) / flatLight_;
    return {std::min(1.0, base[0] * s), std::min(1.0, base[1] * s), std::min(1.0, base[2] * s)};
  }

  const SurfaceField& field_;
  const RenderStyle& style_;
  const SurfaceSampling& s_;
  GroundSurface& out_;
  SimTK::Vec3 key_, fill_;
  double flatLight_ = 1;
};

}  // namespace

void setShadowPlane(const SurfaceField& field, double x, double z, GroundSurface& out) {
  constexpr double kStep = 0.02;  // [m]
  const double h = field.height(x, z);
  double hx = (field.height(x + kStep, z) - field.height(x - kStep, z)) / (2 * kStep);
  double hz = (field.height(x, z + kStep) - field.height(x, z - kStep)) / (2 * kStep);
  if (std::abs(hx) > 1 || std::abs(hz) > 1) hx = hz = 0;
  out.shadowPoint = SimTK::Vec3(x, h, z);
  out.shadowNormal = SimTK::Vec3(-hx, 1, -hz).normalize();
}

SurfaceSquare surfaceSquare(const CameraSpec& camera, const RenderStyle& style) {
  const double cell = style.gridSpacing;
  return {std::round(camera.target[0] / cell) * cell, std::round(camera.target[2] / cell) * cell,
          std::max(1, static_cast<int>(std::ceil(groundReach(style, camera) / cell)))};
}

double groundReach(const RenderStyle& style, const CameraSpec& camera) {
  const double targetDistance = (camera.target - camera.eye).norm();
  return style.depthCue ? std::max(style.groundHalfSize, (style.depthCueEnd + 1) * targetDistance)
                        : style.groundHalfSize;
}

GroundSurface buildGroundSurface(const SurfaceField& field, const CameraSpec& camera, const RenderStyle& style,
                                 const SurfaceSampling& sampling) {
  GroundSurface out;
  const double cell = style.gridSpacing;
  const SurfaceSquare square = surfaceSquare(camera, style);
  const int cells = square.cells;
  const double cx = square.cx, cz = square.cz;
  SurfaceBuilder builder(field, style, sampling, out);
  for (int i = -cells; i < cells; ++i)
    for (int j = -cells; j < cells; ++j) builder.cell(cx + i * cell, cz + j * cell, cell, 0);
  const int perMajor = std::max(style.majorGridEvery, 1);
  for (int k = -cells; k <= cells; ++k) {
    std::vector<SimTK::Vec3>& lines = k % perMajor == 0 ? out.majorLines : out.minorLines;
    for (int i = -cells; i < cells; ++i) {
      builder.drape(cx + i * cell, cz + k * cell, cx + (i + 1) * cell, cz + k * cell, 0, lines);
      builder.drape(cx + k * cell, cz + i * cell, cx + k * cell, cz + (i + 1) * cell, 0, lines);
    }
  }
  setShadowPlane(field, camera.target[0], camera.target[2], out);
  return out;
}

std::optional<double> drawnHeightAt(const GroundSurface& surface, double x, double z) {
  std::optional<double> best;
  const std::vector<float>& p = surface.positions;
  for (std::size_t t = 0; t + 9 <= p.size(); t += 9) {
    const double ax = p[t], az = p[t + 2], bx = p[t + 3], bz = p[t + 5], cx = p[t + 6], cz = p[t + 8];
    const double det = (bx - ax) * (cz - az) - (cx - ax) * (bz - az);
    if (std::abs(det) < 1e-12) continue;  // vertical (a face at an edge) or degenerate
    const double u = ((x - ax) * (cz - az) - (cx - ax) * (z - az)) / det;
    const double v = ((bx - ax) * (z - az) - (x - ax) * (bz - az)) / det;
    constexpr double kInside = -1e-9;
    if (u < kInside || v < kInside || u + v > 1 - kInside) continue;
    const double h = p[t + 1] + u * (p[t + 4] - p[t + 1]) + v * (p[t + 7] - p[t + 1]);
    if (!best || h > *best) best = h;
  }
  return best;
}

}  // namespace ridersim::render
