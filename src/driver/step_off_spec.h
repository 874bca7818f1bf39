#pragma once
// A rider who steps off the vehicle (scenario key `driver.step_off`), SI. Only a scenario that asks
// for it gets the releasable feet (driver_model.h, DriverAttachment::releasableFeet), so every other
// run keeps its welded feet, its speed and its results.

namespace ridersim::driver {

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
};

}  // namespace ridersim::driver
