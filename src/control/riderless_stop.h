#pragma once
// RiderlessStop: how the product controller brings the vehicle alone to rest after rider_absent
// (control/product_law.h, item 5), quickly enough for the drive cut 1 s after the last foot leaves
// (eKFV Annex 2.4) and with the chassis upright and still at the end, so that the cut leaves it there.
//
// The vehicle alone is a pendulum: its chassis' centre of mass hangs below the axle (l < 0: 8.5 cm
// for the shipped vehicle). Braking tilts it forward, since the wheels' braking torque reacts on it;
// steady braking at a holds it at the pitch where gravity balances that torque, about 15.6° per m/s²
// on the linear model with the rotors coupled, so the forward pitch-limit shutdown (30°) caps it near
// 1.75 m/s², and the stop from 1 m/s takes at least 0.57 s. A speed ramp through the balance gains
// lags and swings the chassis past that (32° at 1.5 m/s², the shutdown) and ends with it still
// tilted; cut then, it swings back and the swing rolls the wheels (src/control/README.md, "Drive
// cut after a dismount").
//
// So the stop is planned as a pitch trajectory: the chassis tilts to `pitch` along a half-cosine over
// `ramp` seconds, holds it while the vehicle decelerates, and comes back to upright just as the speed
// reaches zero. For a given pitch history the planar model's nonlinear equations (planar_model.h, eq. 14
// without the linearisation) give the wheels' acceleration and the motor torque exactly:
//   sum of both rows:  (M11 + M12(th)) th'' + (M12(th) + M22) phi'' - M g l sin th - M R l sin th th'^2 = 0
//   the wheels' row:   C = M12(th) th'' + M22 phi'' - M R l sin th th'^2
// (M11 = M l² + J + 2 J_m N (N - 2), M12(th) = M R l cos th + 2 J_m N (1 - N), M22 = 2 m R² + 2 J_r + M R²:
// control/planar_parameters.h, PlanarMass, with the rotors' coupling of chassis and wheels, a third
// of M11 and of M12 for the vehicle alone; src/control/README.md, "Drive cut after a dismount",
// derives it). The controller tracks this state with the torque C as feedforward and its riderless
// gains on the error; on the planar model the tracking is exact and the chassis ends upright at rest.
//
// Coming back upright rolls the wheels back: by the first row summed, a pitch rate th' alone moves
// the wheels at -(M11 + M12)/(M12 + M22)·th' (+0.217 rad/s per rad/s for the shipped vehicle: the
// chassis' pendulum swinging forward pulls the axle back), so returning from th while the vehicle
// barely rolls any more moves it back by about R·0.217·th (4.8 cm per radian): 1.7 cm from 27° on a
// single half-cosine, after the speed has first fallen below 5 cm/s. So the return can come in two
// steps (`returnFraction`): to that fraction of the tilt over a ramp, while the vehicle still rolls fast
// enough for the swing not to reverse it, then upright over another ramp as it comes to rest (0.6 cm
// from 28°, half-way, from 1.15 m/s). On the simulated vehicle that advantage did not hold, so the
// product controller's default is one step (controller.product.riderless_stop_return_fraction 0).
// The hold time is what stops the vehicle from v0: each ramp loses its share of the wheel speed, the hold loses the rest at the constant rate. A start too slow
// for the ramps tilts less, with no hold: the tilt whose ramps lose v0.

#include "control/planar_parameters.h"

namespace ridersim::control {

class RiderlessStop {
 public:
  /// The stop's shape.
  struct Shape {
    double forwardPitch = 0;   ///< [rad] > 0: the tilt braking forward
    double backwardPitch = 0;  ///< [rad] > 0: ... and reversing
    double ramp = 0;           ///< [s] > 0: each tilt and return step takes this long
    /// [0, 1): the return's first step comes back to this fraction of the tilt; 0: in one step.
    double returnFraction = 0;
  };
  /// `plant`: the planar model of the vehicle alone as built, the rotors' coupling included.
  RiderlessStop(const PlanarParameters& plant, const Shape& shape);

  /// The stop from the speed v0 [m/s].
  struct Plan {
    double pitch = 0;     ///< the held tilt, signed with v0 [rad]
    double hold = 0;      ///< [s]
    double duration = 0;  ///< tilt, hold, return; 0 from rest [s]
    double speed = 0;     ///< v0 [m/s]
  };
  Plan plan(double v0) const;

  /// The planned state and torque tau seconds into the plan (after its end: at rest, upright).
  struct Point {
    double pitch = 0, pitchRate = 0;  ///< [rad, rad/s]
    double speed = 0;                 ///< over the ground, R·phi' [m/s]
    double acceleration = 0;          ///< R·phi'' [m/s²]
    double torque = 0;                ///< C, both wheels [N·m]
  };
  Point at(const Plan& plan, double tau) const;

  /// The speed over the ground [m/s] the vehicle would roll on at, on average over its chassis' swing,
  /// if its drive were cut now, at `speed` [m/s] with the chassis at `pitch` [rad] pitching at
  /// `pitchRate` [rad/s]. Unpowered (C = 0) the wheels' row keeps M12(th)·th' + M22·phi' (header), so
  /// that speed is v + R·M12(pitch)·pitchRate/M22: -7.2 cm/s per rad/s of pitch rate for the shipped vehicle.
  double unpoweredSpeed(double speed, double pitch, double pitchRate) const;

 private:
  struct Pitch {
    double angle, rate, acceleration;
  };
  /// A step of the pitch: a half-cosine from `from` to `to` [rad] over one ramp.
  struct Step {
    double from, to;
  };
  /// The steps back upright from a hold at `pitch` (one or two, as the return fraction asks), their count.
  int returnSteps(double pitch, Step steps[2]) const;
  Pitch stepPitch(const Step& step, double u) const;
  Pitch pitchAt(const Plan& plan, double tau) const;
  /// phi'' for the pitch history's value at a time [rad/s²].
  double wheelAcceleration(const Pitch& p) const;
  /// The wheel speed lost from the plan's start to tau [rad/s].
  double speedLost(const Plan& plan, double tau) const;
  /// ... over a step, from its start to `u` seconds into it.
  double stepLoss(const Step& step, double u) const;
  /// ... over the tilt and the return of a plan held at `pitch`, the hold left out.
  double rampsLoss(double pitch) const;

  PlanarMass mass_;
  double Mgl_, R_;
  Shape shape_;
};

}  // namespace ridersim::control
