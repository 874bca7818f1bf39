#pragma once
// The speed set-point the balance controller follows, advanced once per controller sample.
//
// Two sources, as in the paper's Table V: an external profile (categories A and B) and a set-point
// assigned by the driver through the chassis pitch (categories C and D): leaning the vehicle
// forward beyond a dead band commands a forward acceleration proportional to the excess pitch.

#include <memory>

#include "control/reference_profile.h"
#include "core/fields.h"
#include "core/units.h"

namespace ridersim::control {

/// Parameters of the driver-assigned set-point (SI: rad, m/s, m/s²).
struct DriverLeanSetpoint {
  double gain = 0;             ///< commanded acceleration per radian of pitch beyond the dead band [m/s²/rad]
  double deadBand = 0;         ///< |pitch| below which no acceleration is commanded [rad]
  double maxSpeed = 0;         ///< forward speed limit [m/s]
  double maxReverseSpeed = 0;  ///< backward speed limit [m/s], >= 0
  double maxAcceleration = 0;  ///< |commanded acceleration| limit [m/s²]

  /// A scenario's `setpoint.driver_lean`: a file gives all but the reverse limit.
  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"gain_m_per_s2_per_deg", "commanded acceleration per degree of pitch beyond the dead band"}
                 .in("m/s² per deg", 1.0 / units::kDegree).within(Range::closed(-100, 100)).mustGive(), gain);
    v.number(Info{"dead_band_deg", "|pitch| below which no acceleration is commanded"}.in("deg", units::kDegree)
                 .within(Range::closed(0, 30)).mustGive(), deadBand);
    v.number(Info{"max_speed_m_per_s", "forward speed limit"}.in("m/s").within(Range::closed(0, 10)).mustGive(),
             maxSpeed);
    v.number(Info{"max_reverse_speed_m_per_s", "backward speed limit"}.in("m/s").within(Range::closed(0, 10)),
             maxReverseSpeed);
    v.number(Info{"max_acceleration_m_per_s2", "|commanded acceleration| limit"}.in("m/s²")
                 .within(Range::closed(0.01, 20)).mustGive(), maxAcceleration);
  }
};

/// The reference the controller tracks at one sample.
struct SpeedReference {
  double speed = 0;         ///< [m/s]
  double position = 0;      ///< ∫ speed dt [m]
  double acceleration = 0;  ///< [m/s²]
};

class ProfileSCurve;
class PacedBraking;

class SpeedSetpoint {
 public:
  static SpeedSetpoint external(ReferenceProfile profile);
  /// The external profile's S-curve (control/profile_s_curve.h): its acceleration changes reached at
  /// `jerk` [m/s³] (0: the profile itself, as external()), and its braking's onsets and releases
  /// paced at `brakingPace` [1/s] instead (control/paced_braking.h; 0: as every other corner).
  static SpeedSetpoint externalSCurve(ReferenceProfile profile, double jerk, double brakingPace = 0);
  static SpeedSetpoint driverLean(const DriverLeanSetpoint& parameters);

  bool isDriverAssigned() const { return driverAssigned_; }

  /// The reference at time t, given the previous sample's reference, the measured chassis pitch and
  /// the sample period dt.
  SpeedReference next(const SpeedReference& previous, double t, double pitch, double dt) const;

 private:
  SpeedSetpoint() = default;
  bool driverAssigned_ = false;
  ReferenceProfile profile_;
  std::shared_ptr<const ProfileSCurve> sCurve_;  ///< set: the profile's S-curve is followed
  std::shared_ptr<const PacedBraking> paced_;    ///< set: added to it (or to the profile)
  DriverLeanSetpoint lean_;
};

/// Acceleration the driver commands with `pitch` (dead band and limit applied) [m/s²].
double leanAcceleration(const DriverLeanSetpoint& p, double pitch);

}  // namespace ridersim::control
