#pragma once
// TorqueHeadroom: the motors near saturation. When the total wheel torque the controller commands
// stays above a share of what the two motors can give (2·N·peak) for a time, the balance can no longer
// be guaranteed: the next disturbance would need torque that is not there. First a warning
// (`torque_headroom_warning`); if the command goes on to stay above a higher share for the same time,
// a speed reduction (`torque_headroom_speed_reduction`, SafetyAction::SpeedCap): the speed reference
// is capped below the speed at that moment, reached at the safety deceleration
// (balance_controller.h). Each fires once.

#include <memory>
#include <optional>

#include "control/safety_mode.h"
#include "core/fields.h"

namespace ridersim::control {

/// A scenario's `safety.torque_headroom` (all but the peak torque, which is the vehicle's). Off by
/// default, so that the shipped scenarios ride as before.
struct TorqueHeadroomSettings {
  double peakWheelTorque = 0;   ///< what both motors give at the wheels, 2·N·peak [N·m]
  double warningShare = 0.8;    ///< |command| / peak for the warning [1]
  double reductionShare = 0.9;  ///< |command| / peak for the speed reduction [1]
  double holdTime = 0.1;        ///< how long the share must be exceeded [s]
  double speedReduction = 0.5;  ///< the cap: this much below the speed reference at the trip [m/s]
  bool enabled = false;         ///< whether the run watches the headroom at all

  template <class V>
  void fields(V& v) {
    using fields::Info;
    const yaml::Range share = yaml::Range::closed(10, 100);
    v.flag(Info{"enabled", "warn, then cap the speed, when the motors near saturation"}, enabled);
    v.number(Info{"warning_percent_peak", "|command| / (2·N·peak torque) for the warning"}.in("%", 0.01)
                 .within(share), warningShare);
    v.number(Info{"reduction_percent_peak", "... for the speed reduction"}.in("%", 0.01).within(share),
             reductionShare);
    v.number(Info{"hold_s", "how long the share must be exceeded"}.in("s").within(yaml::Range::closed(0.001, 5)),
             holdTime);
    v.number(Info{"speed_reduction_m_per_s", "the cap, below the speed reference at the trip"}.in("m/s")
                 .within(yaml::Range::closed(0.01, 5)), speedReduction);
  }
};

class TorqueHeadroom : public SafetyMode {
 public:
  TorqueHeadroom(const ControllerMemory& memory, TorqueHeadroomSettings settings, double period,
                 std::shared_ptr<EventLog> log);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  TorqueHeadroomSettings settings_;
  // When the command last went above each share (empty: below now). Samples come once, in time order.
  mutable std::optional<double> warningSince_, reductionSince_;
  mutable bool warned_ = false, reduced_ = false;
};

}  // namespace ridersim::control
