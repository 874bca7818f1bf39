#include "sim/start_clearance.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/side.h"

namespace ridersim::sim {

namespace {

/// The smallest x0 of `step` that puts its edge on or beyond the rim of the wheel centred at `centre`
/// (radius R), where the rim comes down to the step's height: x0 + z·tan(angle) >= x + reach.
double clearingX(const ground::HeightFeature& step, const SimTK::Vec3& centre, double R) {
  const double below = centre[1] - step.height;  // the centre above the step's top
  const double reach = below < R ? std::sqrt(R * R - below * below) : 0.0;
  return centre[0] + reach - centre[2] * std::tan(step.angle);
}

}  // namespace

void checkWheelsClearOfEdges(const model::Rig& rig, const SimTK::State& resting, const ground::GroundSpec& ground) {
  const vehicle::VehicleModel& v = rig.vehicle();
  const double R = v.spec().wheel.radius;
  std::vector<Diagnostic> errors;
  for (std::size_t i = 0; i < ground.features.size(); ++i) {
    const ground::HeightFeature& f = ground.features[i];
    if (f.shape != ground::HeightFeature::Shape::Step || f.height <= 0) continue;
    double needed = -1e300;
    for (Side side : kBothSides) {
      const SimTK::Vec3 c = v.wheel(side).getBodyOriginLocation(resting);
      if (c[2] >= f.z0 && c[2] <= f.z1) needed = std::max(needed, clearingX(f, c, R));
    }
    if (f.x >= needed) continue;
    errors.push_back({Diagnostic::Severity::Error, ground.sourceFile, 0, 0, fmt::format("features[{}].x_m", i),
                      fmt::format("a wheel at rest at the start stands on this step's corner ({:.1f} mm inside its "
                                  "rim): expected x_m >= {:.3f} m (the wheel touching the edge)",
                                  (needed - f.x) * 1e3, std::ceil(needed * 1e3) / 1e3)});
  }
  if (!errors.empty()) throw InputError(errors);
}

}  // namespace ridersim::sim
