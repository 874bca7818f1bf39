#include "model/handlebar_stem.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/units.h"

namespace ridersim::model {

namespace {

using driver::HandlebarRule;

/// Largest spacing of the heights probed across the stem range [m]; roots are then bisected.
constexpr double kProbeStep = 0.005;

std::optional<HandlebarSetting> trySetting(const vehicle::VehicleGeometry& g, const anthropometry::SegmentSet& set,
                                           const driver::DriverPosture& posture, double height) {
  const std::array<SimTK::Vec3, 2> grips = gripStations(g, height);
  try {
    HandlebarSetting s;
    s.gripAboveAxle = height;
    s.X_VS = driver::placeStanceForCom(set, posture, SimTK::Transform(SimTK::Vec3(0, g.platformTopAboveAxle, 0)),
                                       grips, 0.0);
    s.pose = driver::solveReferencePose(set, posture, {~s.X_VS * grips[0], ~s.X_VS * grips[1]});
    return s;
  } catch (const InputError&) {
    return std::nullopt;  // out of reach at this height
  }
}

double elbowFlexion(const HandlebarSetting& s) { return 0.5 * (s.pose.elbowFlexion[0] + s.pose.elbowFlexion[1]); }

class StemSearch {
 public:
  StemSearch(const vehicle::VehicleGeometry& g, const anthropometry::SegmentSet& set, const driver::DriverPosture& posture)
      : g_(g), set_(set), posture_(posture) {
    const double span = g.gripAboveAxleMax - g.gripAboveAxleMin;
    const int n = std::max(1, static_cast<int>(std::ceil(span / kProbeStep)));
    for (int i = 0; i <= n; ++i) {
      const double h = i == n ? g.gripAboveAxleMax : g.gripAboveAxleMin + span * i / n;
      probes_.push_back({h, trySetting(g, set, posture, h)});
    }
  }

  /// The reachable height with elbow flexion `target` nearest to `near`, if the range has one.
  std::optional<HandlebarSetting> solve(double target, double near) const {
    std::optional<HandlebarSetting> best;
    for (std::size_t i = 0; i + 1 < probes_.size(); ++i) {
      const auto &a = probes_[i], &b = probes_[i + 1];
      if (!a.setting || !b.setting) continue;
      const double fa = elbowFlexion(*a.setting) - target, fb = elbowFlexion(*b.setting) - target;
      if (fa * fb > 0) continue;
      std::optional<HandlebarSetting> root = bisect(a.height, fa, b.height, target);
      if (root && (!best || std::abs(root->gripAboveAxle - near) < std::abs(best->gripAboveAxle - near)))
        best = root;
    }
    return best;
  }

  /// The reachable probe whose elbow flexion is nearest to [lo, hi] (then nearest to `near`).
  std::optional<HandlebarSetting> closest(double lo, double hi, double near) const {
    std::optional<HandlebarSetting> best;
    double bestMiss = 0;
    for (const Probe& p : probes_) {
      if (!p.setting) continue;
      const double f = elbowFlexion(*p.setting), miss = std::max({lo - f, f - hi, 0.0});
      if (!best || miss < bestMiss - 1e-12 ||
          (miss < bestMiss + 1e-12 && std::abs(p.height - near) < std::abs(best->gripAboveAxle - near))) {
        best = p.setting;
        bestMiss = miss;
      }
    }
    return best;
  }

 private:
  struct Probe {
    double height;
    std::optional<HandlebarSetting> setting;
  };

  std::optional<HandlebarSetting> bisect(double lo, double flo, double hi, double target) const {
    std::optional<HandlebarSetting> mid;
    for (int k = 0; k < 60 && hi - lo > 1e-10; ++k) {
      const double h = 0.5 * (lo + hi);
      mid = trySetting(g_, set_, posture_, h);
      if (!mid) return std::nullopt;  // a reach gap inside one probe step: skip this bracket
      const double f = elbowFlexion(*mid) - target;
      if (f * flo > 0) {
        lo = h;
        flo = f;
      } else {
        hi = h;
      }
    }
    return mid ? mid : trySetting(g_, set_, posture_, 0.5 * (lo + hi));
  }

  const vehicle::VehicleGeometry& g_;
  const anthropometry::SegmentSet& set_;
  const driver::DriverPosture& posture_;
  std::vector<Probe> probes_;
};

}  // namespace

std::array<SimTK::Vec3, 2> gripStations(const vehicle::VehicleGeometry& g, double gripAboveAxle) {
  return {SimTK::Vec3(g.gripForward, gripAboveAxle, -g.gripHalfSpacing),
          SimTK::Vec3(g.gripForward, gripAboveAxle, g.gripHalfSpacing)};
}

HandlebarSetting fitHandlebar(const vehicle::VehicleGeometry& g, const anthropometry::SegmentSet& set,
                              const driver::DriverPosture& posture) {
  const HandlebarRule& rule = posture.handlebar;
  const double nominal = g.gripAboveAxle;
  std::optional<HandlebarSetting> chosen;
  if (rule.stem == HandlebarRule::Stem::Fixed) {
    // The nominal setting, computed exactly as without a stem, when it is comfortable.
    const std::optional<HandlebarSetting> atNominal = trySetting(g, set, posture, nominal);
    if (atNominal && elbowFlexion(*atNominal) >= rule.minElbowFlexion &&
        elbowFlexion(*atNominal) <= rule.maxElbowFlexion)
      return *atNominal;
    if (g.gripAboveAxleMax > g.gripAboveAxleMin) {
      const StemSearch search(g, set, posture);
      std::optional<HandlebarSetting> low = search.solve(rule.minElbowFlexion, nominal),
                                      high = search.solve(rule.maxElbowFlexion, nominal);
      if (low && high)
        chosen = std::abs(low->gripAboveAxle - nominal) <= std::abs(high->gripAboveAxle - nominal) ? low : high;
      else
        chosen = low ? low : high;
      if (!chosen) chosen = search.closest(rule.minElbowFlexion, rule.maxElbowFlexion, nominal);
    }
    if (!chosen) chosen = atNominal;  // a column that does not adjust: reachable, if not comfortable
  } else {
    const StemSearch search(g, set, posture);
    chosen = search.solve(rule.elbowFlexion, nominal);
    if (!chosen) chosen = search.closest(rule.elbowFlexion, rule.elbowFlexion, nominal);
  }
  if (!chosen)
    throw InputError("handlebar",
                     fmt::format("a {:.2f} m subject cannot reach the grips in this posture at any stem setting "
                                 "({:.3f}-{:.3f} m above the axle): change the posture or the stem range",
                                 set.subject.height, g.gripAboveAxleMin, g.gripAboveAxleMax));
  return *chosen;
}

}  // namespace ridersim::model
