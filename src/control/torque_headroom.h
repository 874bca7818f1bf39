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

namespace ridersim {

struct TorqueHeadroomSettings {
  double peakWheelTorque = 0;   ///< what both motors give at the wheels, 2·N·peak [N·m]
  double warningShare = 0.8;    ///< |command| / peak for the warning [1]
  double reductionShare = 0.9;  ///< |command| / peak for the speed reduction [1]
  double holdTime = 0.1;        ///< how long the share must be exceeded [s]
  double speedReduction = 0.5;  ///< the cap: this much below the speed reference at the trip [m/s]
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

}  // namespace ridersim
