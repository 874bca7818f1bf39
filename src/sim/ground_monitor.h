#pragma once
// GroundMonitor: how the vehicle met each sharp feature of its ground (a kerb, a step down, a
// pothole), at the controller's samples, for the summary: when a wheel reached it, whether the
// vehicle got past it, and what happened meanwhile (the wheel loads, motor saturation, wheel slip,
// pitch), so that a vehicle stopped by a kerb or fallen at it can be told why.
//
// A wheel has reached a feature once its centre is within a wheel radius of the feature's first edge;
// the vehicle is past it once both wheel centres are a wheel radius beyond its last edge. The
// encounter's record goes on after that until the vehicle has settled (both wheels on the ground and
// gripping for a while): a vehicle thrown by a kerb may land with its wheels spinning and fall a
// second later, and that fall is the kerb's doing.

#include <optional>
#include <vector>

#include "core/fields.h"
#include "core/named_enum.h"
#include "core/simbody.h"
#include "core/units.h"
#include "ground/ground_spec.h"
#include "model/rig.h"
#include "sim/run_monitor.h"
#include "sim/run_status.h"

namespace ridersim::sim {

/// The encounter of the vehicle with one step or pothole.
struct FeatureEncounter {
  int feature = 0;                  ///< index in the ground's features
  bool reached = false;
  double reachTime = 0;             ///< [s]
  bool passed = false;
  double passTime = 0;              ///< [s]
  double loadBefore = 0;            ///< the larger wheel load when it was reached [N]
  double peakLoad = 0;              ///< the largest wheel load from reaching it until settled [N]
  bool motorsSaturated = false;     ///< a motor at its torque limit meanwhile (until settled)
  double maxSlipSpeed = 0;          ///< the largest |slip speed| of a wheel meanwhile [m/s]
  double maxAbsPitch = 0;           ///< [rad] meanwhile
  double airborneTime = 0;          ///< [s] meanwhile with both wheels off the ground
  bool settled = false;             ///< past it and back on the ground, gripping (see above)
  double settleTime = 0;            ///< [s]
};

/// What became of the vehicle at a step or pothole: passed (and settled), stopped before it, or fallen
/// there (before it settled after passing counts: a vehicle thrown off the ground by a kerb that lands
/// with its wheels spinning falls because of the kerb).
enum class ObstacleOutcome { NotReached, Passed, Stopped, Fell };
/// Why, from what happened between reaching the feature and settling (or the end of the run).
enum class ObstacleReason { Airborne, Traction, TorqueLimit, Pitch };

}  // namespace ridersim::sim

namespace ridersim {

template <>
struct EnumNames<sim::ObstacleOutcome> {
  static constexpr std::array<std::pair<sim::ObstacleOutcome, std::string_view>, 4> table{{
      {sim::ObstacleOutcome::NotReached, "not reached"},
      {sim::ObstacleOutcome::Passed, "passed"},
      {sim::ObstacleOutcome::Stopped, "stopped"},
      {sim::ObstacleOutcome::Fell, "fell"},
  }};
};

}  // namespace ridersim


namespace ridersim {

template <>
struct EnumNames<sim::ObstacleReason> {
  static constexpr std::array<std::pair<sim::ObstacleReason, std::string_view>, 4> table{{
      {sim::ObstacleReason::Airborne, "thrown off the ground"},
      {sim::ObstacleReason::Traction, "traction"},
      {sim::ObstacleReason::TorqueLimit, "torque limit"},
      {sim::ObstacleReason::Pitch, "pitch"},
  }};
};

}  // namespace ridersim

namespace ridersim::sim {

/// What the vehicle did from reaching a feature until it settled (or the run ended).
struct ReachedFeature {
  double reachTime = 0, loadBefore = 0, peakLoad = 0;
  bool motorsSaturated = false;
  double maxSlipSpeed = 0, maxAbsPitch = 0, airborneTime = 0;
  bool settled = false;

  template <class V>
  void fields(V& v) {
    v.number({"reach_time_s", "when a wheel reached it"}, reachTime);
    v.number({"wheel_load_before_N", "the larger wheel load when it was reached"}, loadBefore);
    v.flag({"motors_saturated", "a motor at its torque limit meanwhile"}, motorsSaturated);
    v.number({"max_slip_speed_m_per_s", "the largest |slip speed| of a wheel meanwhile"}, maxSlipSpeed);
    v.number(fields::Info{"max_abs_pitch_deg", "the largest |pitch| meanwhile"}.out("deg", units::kDegreesPerRadian),
             maxAbsPitch);
    v.number(fields::Info{"airborne_s", "time with both wheels off the ground meanwhile"}.column(), airborneTime);
    v.number(fields::Info{"peak_wheel_load_N", "the largest wheel load from reaching it until settled"}.column(),
             peakLoad);
    v.flag({"settled", "past it and back on the ground, gripping"}, settled);
  }
};

/// One step or pothole of the ground and how the vehicle met it (summary.json's ground.features).
struct FeatureResult {
  ground::HeightFeature::Shape shape = ground::HeightFeature::Shape::Step;
  double x = 0, height = 0;
  ObstacleOutcome outcome = ObstacleOutcome::NotReached;
  std::vector<ObstacleReason> reasons;
  bool reached = false, passed = false;
  std::optional<ReachedFeature> encounter;  ///< empty: not reached
  std::optional<double> passTime, settleTime;

  template <class V>
  void fields(V& v) {
    v.choice({"shape", "the feature's shape"}, shape);
    v.number({"x_m", "where it starts"}, x);
    v.number({"height_m", "its height, up positive"}, height);
    v.choice(fields::Info{"outcome", "what became of the vehicle there"}.column(), outcome);
    v.choices({"reasons", "why it did not simply pass"}, reasons);
    v.flag({"reached", "a wheel came within a radius of its first edge"}, reached);
    v.flag({"passed", "both wheels a radius beyond its last edge"}, passed);
    v.optionalGroup({"encounter", "what happened after reaching it"}, encounter);
    v.optionalNumber(fields::Info{"pass_time_s", "when the vehicle got past it"}.orAbsent(), passTime);
    v.optionalNumber(fields::Info{"settle_time_s", "when the vehicle settled after it"}.orAbsent(), settleTime);
  }
};

/// The encounter `e` with `feature` in a run that ended `status`.
FeatureResult featureResultOf(const FeatureEncounter& e, const ground::HeightFeature& feature, RunStatus status);

class GroundMonitor : public SimTK::PeriodicEventHandler, public RunMonitor {
 public:
  /// One encounter per step and pothole of `ground` (all listed by the constructor).
  GroundMonitor(const model::Rig& rig, const ground::GroundSpec& ground, double period);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  const std::vector<FeatureEncounter>& encounters() const { return encounters_; }
  /// ground.features: each encounter, judged with the run's ending.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;

 private:
  const model::Rig& rig_;
  double period_;
  /// Each encounter's feature: its first and last edge cross each wheel's path at their xAt().
  std::vector<ground::HeightFeature> features_;
  /// Since when both wheels have been loaded and gripping [s] (-1: not now), per encounter: the
  /// handler's own bookkeeping between samples.
  mutable std::vector<double> grippingSince_;
  mutable std::vector<FeatureEncounter> encounters_;
};

}  // namespace ridersim::sim
