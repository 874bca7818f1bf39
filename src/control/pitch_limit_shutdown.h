#pragma once
// PitchLimitShutdown: the last line of a commercial vehicle's safety: once the chassis pitches beyond
// a limit (about 20° backwards on the vehicles on the market; a separate, usually larger, limit
// forwards), balancing can no longer be trusted and the vehicle shuts its motors down rather than
// drive hard into the ground. Here: ControllerMode::Shutdown (no torque from the next sample on) and
// a `pitch_limit_shutdown` event at the crossing, interpolated between the bracketing samples.
//
// Pitch is positive forward (src/model/README.md, "Frames and units"): backwards is pitch < 0.

#include <memory>
#include <optional>

#include "control/safety_detector.h"
#include "control/safety_mode.h"
#include "core/fields.h"
#include "core/units.h"
#include "vehicle/vehicle_sensors.h"

namespace ridersim::control {

/// A scenario's `safety.pitch_shutdown`.
struct PitchLimitSettings {
  double backward = 20 * units::kDegree;  ///< [rad] > 0: shut down at pitch <= -backward
  double forward = 30 * units::kDegree;   ///< [rad] > 0: shut down at pitch >= forward
  bool enabled = true;                    ///< whether the run adds the shutdown at all

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.flag(Info{"enabled", "shut the motors down beyond the pitch limits"}, enabled);
    v.number(Info{"backward_deg", "backward pitch that shuts the motors down"}.in("deg", units::kDegree)
                 .within(yaml::Range::closed(1, 60)), backward);
    v.number(Info{"forward_deg", "forward pitch that shuts the motors down"}.in("deg", units::kDegree)
                 .within(yaml::Range::closed(1, 60)), forward);
  }
};

class PitchLimitShutdown : public SafetyMode {
 public:
  PitchLimitShutdown(const ControllerMemory& memory, const vehicle::VehicleSensors& sensors, PitchLimitSettings settings,
                     double period, std::shared_ptr<EventLog> log);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const vehicle::VehicleSensors& sensors_;
  PitchLimitSettings settings_;
  mutable std::optional<SampledExcess> last_;  // the previous sample, for the crossing time
};

}  // namespace ridersim::control
