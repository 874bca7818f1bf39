#pragma once
// SpeedLimiter: tilt-back, the speed limit of the vehicles on the market. Over the limit the controller
// does not cap the rider's set-point; it pitches the platform back by moving the pitch it holds the
// chassis at (ControllerMemory::pitchReference, SafetyAction::TiltBack):
//     theta_ref -> -min(gain·(v - v_limit), maxTilt)  while v > v_limit (odometry speed), else 0,
// moved at most `rate` per second so that the platform tilts, not jerks.
//
// Why it slows a leaning rider. A rider who leans forward shifts the COM ahead; once the balance has
// caught it, the chassis stands pitched back by theta_ss (C-driver-setpoint.yaml), and the driver's
// set-point turns that pitch into speed (speed_setpoint.h). The set-point reads the pitch from the
// attitude the controller holds, theta - theta_ref (balance_controller.cpp): with the platform tilted
// back by as much as the rider leans, the lean asks for nothing more, and a deeper tilt asks for less
// speed. With the proportional term alone the speed settles where gain·e = |theta_ss|, 12 % over a
// 1.5 m/s limit for 20°/(m/s) and the 3.9° of scenario C's lean; a larger gain makes the loop through
// the set-point (rate ≈ k_lean·gain/(1 + k_lean/g) = 2 1/s at 20°/(m/s)) too fast for the balance loop
// (poles 5-10 1/s): at 40°/(m/s) the speed oscillated between 1.2 and 2.0 m/s. The integral takes
// the steady excess to zero at that gain (scenarios/tilt-back-speed-limit.yaml). Moving theta_ref back first drives the
// wheels ahead of the rider (an inverted pendulum is tilted back by accelerating under it), so the rider
// feels the platform tip back, the cue commercial vehicles give. The model's rider holds the prescribed
// lean; a real rider would also stand up, which only helps.
//
// Only while riding: once a safety mode brakes, the tilt comes back to zero at the same rate. It acts
// through the driver's lean: with an external set-point there is nothing to push back against (the
// loader refuses the combination).

#include <memory>

#include "control/safety_mode.h"
#include "core/fields.h"
#include "core/units.h"

namespace ridersim::control {

/// A scenario's `safety.tilt_back`. Off by default; needs the driver's set-point.
struct SpeedLimiterSettings {
  double speedLimit = 2.5;                ///< forward speed above which the platform tilts back [m/s]
  double gain = 20 * units::kDegree;      ///< tilt per speed above the limit [rad per m/s]
  double maxTilt = 8 * units::kDegree;    ///< the largest tilt [rad] > 0
  double rate = 10 * units::kDegree;      ///< how fast the tilt may change [rad/s]
  double integralTime = 2;                ///< T_i [s]; +infinity: proportional only
  double onsetMargin = 0.2;               ///< the tilt begins this much below the limit [m/s], < speedLimit
  bool enabled = false;                   ///< whether the run limits the speed at all

  /// v_onset: where the tilt begins [m/s].
  double onsetSpeed() const { return speedLimit - onsetMargin; }

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.flag(Info{"enabled", "tilt the platform back over a speed limit"}, enabled);
    v.number(Info{"speed_limit_m_per_s", "forward speed above which the platform tilts back"}.in("m/s")
                 .within(Range::closed(0.1, 10)), speedLimit);
    v.number(Info{"gain_deg_per_m_per_s", "tilt per speed over the limit"}.in("deg per m/s", units::kDegree)
                 .within(Range::closed(0.1, 200)), gain);
    v.number(Info{"integral_time_s", "T_i of the proportional-integral law"}.in("s").within(Range::closed(0.1, 1e9)),
             integralTime);
    v.number(Info{"onset_below_limit_m_per_s", "the tilt begins this much below the limit (less than the limit)"}
                 .in("m/s").within(Range::closed(0, 5)), onsetMargin);
    v.number(Info{"max_tilt_deg", "the largest tilt"}.in("deg", units::kDegree).within(Range::closed(0.1, 15)),
             maxTilt);
    v.number(Info{"rate_deg_per_s", "how fast the tilt may change"}.in("deg/s", units::kDegree)
                 .within(Range::closed(0.1, 100)), rate);
  }
};

class SpeedLimiter : public SafetyMode {
 public:
  SpeedLimiter(const ControllerMemory& memory, SpeedLimiterSettings settings, double period,
               std::shared_ptr<EventLog> log);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  SpeedLimiterSettings settings_;
  mutable double integral_ = 0;  // ∫e dt [m], >= 0; samples come once, in time order
};

}  // namespace ridersim::control
