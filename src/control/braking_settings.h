#pragma once
// How a safety mode brakes the balanced vehicle to a stop (balance_controller.h, the Braking mode): the
// speed reference ramps down at a deceleration that eases to zero at the end, until the measured
// speed is below the stop speed. Keys of a scenario's `safety` section; the largest pitch the braking
// may reach is the run summary's criterion, not the controller's.

#include "core/fields.h"
#include "core/units.h"

namespace ridersim::control {

struct BrakingSettings {
  double brakingDeceleration = 1.0;  ///< speed-reference ramp in the Braking mode [m/s²]
  double maxBrakingPitch = 20 * units::kDegree;  ///< |pitch| the braking must stay below (reported) [rad]
  double stopSpeed = 0.05;           ///< |measured speed| below which a braked vehicle is at rest [m/s]
  double brakingRelease = 3.0;       ///< the braking's deceleration eases to zero over its last ... [s]

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"braking_deceleration_m_per_s2", "set-point deceleration in the safety state"}.in("m/s²")
                 .within(Range::closed(0.01, 10)), brakingDeceleration);
    v.number(Info{"max_braking_pitch_deg", "|pitch| the braking must stay below (reported)"}.in("deg", units::kDegree)
                 .within(Range::closed(0.5, 60)), maxBrakingPitch);
    v.number(Info{"stop_speed_m_per_s", "|speed| below which a braked vehicle is at rest"}.in("m/s")
                 .within(Range::closed(0.001, 0.5)), stopSpeed);
    v.number(Info{"braking_release_s", "the braking's deceleration eases to zero over its last ..."}.in("s")
                 .within(Range::closed(0, 10)), brakingRelease);
  }
};

}  // namespace ridersim::control
