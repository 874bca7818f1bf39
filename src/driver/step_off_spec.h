#pragma once
// A rider who steps off the vehicle (scenario key `driver.step_off`), SI. Only a scenario that asks
// for it gets the releasable feet (driver_model.h, DriverAttachment::releasableFeet), so every other
// run keeps its welded feet, its speed and its results.

#include "core/fields.h"

namespace ridersim::driver {

/// A scenario's `driver.step_off`.
struct StepOffSpec {
  double time = 0;               ///< the left foot and both hands leave [s]
  double secondFootDelay = 0.3;  ///< the right foot leaves this long after the left [s]
  double stepBack = 0.5;         ///< the pelvis ends this far behind where it was, horizontally [m]
  double stepDuration = 0.6;     ///< ... reached over this time after the second foot, with the drop
                                 ///< of the platform's height to the ground [s]
  // The ground support that carries the rider once off (dismount_support.h).
  double stiffness = 2e4;           ///< translational, on the pelvis [N/m]
  double damping = 2.5e3;           ///< [N·s/m]
  double torsionalStiffness = 3e3;  ///< on the pelvis's orientation [N·m/rad]
  double torsionalDamping = 100;    ///< [N·m·s/rad]

  /// `time_s` plus `second_foot_after_s` is checked against the run's duration by the scenario loader.
  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"time_s", "the left foot and both hands leave"}.in("s").within(Range::closed(0, 3600)).mustGive(),
             time);
    v.number(Info{"second_foot_after_s", "the right foot leaves this long after the left"}.in("s")
                 .within(Range::closed(0, 5)), secondFootDelay);
    v.number(Info{"step_back_m", "the pelvis ends this far behind where it was"}.in("m").within(Range::closed(0, 3)),
             stepBack);
    v.number(Info{"step_duration_s", "... reached over this time after the second foot"}.in("s")
                 .within(Range::closed(0.05, 10)), stepDuration);
    v.number(Info{"support_stiffness_N_per_m", "the ground support's translational stiffness on the pelvis"}
                 .in("N/m").within(Range::closed(100, 1e6)), stiffness);
    v.number(Info{"support_damping_N_s_per_m", "... its damping"}.in("N·s/m").within(Range::closed(0, 1e5)), damping);
    v.number(Info{"support_torsional_stiffness_N_m_per_rad", "... its stiffness on the pelvis's orientation"}
                 .in("N·m/rad").within(Range::closed(1, 1e5)), torsionalStiffness);
    v.number(Info{"support_torsional_damping_N_m_s_per_rad", "... its torsional damping"}.in("N·m·s/rad")
                 .within(Range::closed(0, 1e4)), torsionalDamping);
  }
};

}  // namespace ridersim::driver
