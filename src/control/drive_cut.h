#pragma once
// When the product controller may switch the motors off after the rider left (control/product_law.h,
// item 5; eKFV Annex 2.4: the drive cut within 1 s of the rider leaving).
//
// The vehicle alone is a pendulum: the chassis' centre of mass hangs 8.5 cm below the axle (bodies/
// vehicle.yaml, the riderless planar model in summary.json `gains.riderless`), so unpowered it does not
// fall, but it keeps whatever it holds when the drive is cut. Braking tilts the chassis forward (the
// wheels' braking torque reacts on it: about 16° per m/s², src/control/README.md, "Drive cut after a
// dismount"), and switched off at rest but still tilted it swings back as a free pendulum and the swing
// rolls the wheels: measured at 1 m/s, cut at 23° pitch, the vehicle rocked ±20° and crept 17 cm in 2 s;
// a cut at speed (the pitch-limit shutdown at 30°) ran it back up to 1 m/s. Nor does `stopped` (the
// speed under 5 cm/s) mean the unpowered vehicle stays put: the wheels keep their momentum with the
// chassis' (M12·th' + M22·phi', control/riderless_stop.h), and the 100 kg dismount, cut at 3.4 cm/s
// pitching at 9.5°/s, rolled on at 2.4 cm/s and drifted 2.5 cm. So the drive is cut only once the
// vehicle is at rest (Stopped), the chassis upright and still, `drive_cut_delay_s` after the last foot
// left and, with `drive_cut_drift_m_per_s` set (opt-in), the speed it would roll on at unpowered within it.

#include "control/product_settings.h"

namespace ridersim::control {

/// The riderless vehicle as the controller measures it at a sample.
struct DriveCutInputs {
  double sinceLastFoot = 0;  ///< [s] since both load cells first read no foot
  bool stopped = false;      ///< the brake-to-stop has ended at rest (ControllerMode::Stopped)
  double pitch = 0;          ///< [rad] IMU
  double pitchRate = 0;      ///< [rad/s] IMU
  double unpoweredSpeed = 0; ///< [m/s] the speed it would roll on at unpowered (RiderlessStop::unpoweredSpeed)
};

/// Whether the motors may be switched off now.
bool driveCutDue(const ProductControllerSettings& settings, const DriveCutInputs& in);

}  // namespace ridersim::control
