#pragma once
// A driver motion from an OpenSim table of joint angles (opensim_table.h), e.g. the output of
// OpenSim's Inverse Kinematics or a run's own joint_angles.mot.
//
// Which column drives which joint (`driver.motion_table.columns` in a scenario). Without a setting a
// joint takes ridersim's own column if the table has it (`knee_left_flexion`, as a run's
// joint_angles.mot names it), else the coordinate of OpenSim's full-body models (Rajagopal et al.
// 2016, and gait2392 / Hamner 2010 for the legs):
//
//   ridersim joint   OpenSim coordinate   sign   OpenSim's convention
//   hip_<side>       hip_flexion_r / _l    +     flexion positive (all three models)
//   knee_<side>      knee_angle_r / _l     +     Rajagopal 2016: flexion positive, 0..120°;
//                                                gait2392 writes flexion negative (-120..10°): map it
//                                                as "-knee_angle_r"
//   elbow_<side>     elbow_flex_r / _l     +     flexion positive
//
// ridersim's convention: flexion positive for all three (knee and elbow bend, the hip folds the
// trunk toward the thigh), the same anatomical angles as joint_angles.mot's columns. A setting names a
// column, "-name" for a column of the opposite sign, or "hold" to keep the joint at the reference.
// Other coordinates (pelvis, lumbar, shoulders, wrists, ankles) drive nothing: in ridersim the trunk
// and the arms follow under postural control and the ankles follow the knees and hips
// (driver/ankle_lock.h), so they are results of the motion, not inputs.
//
// The driver starts in ridersim's reference posture on this vehicle; what a table prescribes is each
// joint's change from the table's first row, from `start_s` on (before it the reference is held).
// Prescribed motion needs continuous accelerations (C2): each column is, optionally, low-pass
// filtered (a 2nd-order Butterworth run forward and backward, zero lag, as OpenSim's tools filter
// coordinates before inverse dynamics), then interpolated by a quintic spline (Woltring's GCVSPL, the
// spline OpenSim's GCVSpline wraps, here Simbody's SplineFitter with no smoothing): C4, through
// every sample, so a clean recording is reproduced to its printed digits.

#include <string>

#include "core/fields.h"
#include "motion/motion_profile.h"
#include "motion/opensim_table.h"

namespace ridersim::motion {

/// `driver.motion_table`: how an OpenSim table drives the driver.
struct MotionTableSettings {
  /// The column of each prescribed joint: a name, "-name" (opposite sign), "hold"; empty: the default
  /// map above.
  struct Columns {
    std::string elbowLeft, elbowRight, hipLeft, hipRight, kneeLeft, kneeRight;
    std::string& of(ActuatedJoint joint, Side side);
    const std::string& of(ActuatedJoint joint, Side side) const;

    template <class V>
    void fields(V& v) {
      using fields::Info;
      const char* how = "a column, '-column' for the opposite sign, or 'hold'; none: ";
      v.text(Info{"elbow_left", std::string(how) + "elbow_left_flexion, else elbow_flex_l"}, elbowLeft);
      v.text(Info{"elbow_right", std::string(how) + "elbow_right_flexion, else elbow_flex_r"}, elbowRight);
      v.text(Info{"hip_left", std::string(how) + "hip_left_flexion, else hip_flexion_l"}, hipLeft);
      v.text(Info{"hip_right", std::string(how) + "hip_right_flexion, else hip_flexion_r"}, hipRight);
      v.text(Info{"knee_left", std::string(how) + "knee_left_flexion, else knee_angle_l (Rajagopal 2016)"}, kneeLeft);
      v.text(Info{"knee_right", std::string(how) + "knee_right_flexion, else knee_angle_r (Rajagopal 2016)"}, kneeRight);
    }
  } columns;
  double startTime = 0;       ///< [s] run time of the table's first row
  double lowpassCutoff = 0;   ///< [Hz] 0: no filter

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.section(Info{"columns", "the table's column that drives each joint (a .mot/.sto motion)"}, columns);
    v.number(Info{"start_s", "run time of the table's first row; the reference posture is held before it"}
                 .in("s").within(yaml::Range::closed(0, 3600)), startTime);
    v.number(Info{"lowpass_cutoff_hz", "zero-lag Butterworth low-pass of every column before the spline; 0: none "
                  "(6 Hz is usual for motion capture)"}.in("Hz").within(yaml::Range::closed(0, 1000)), lowpassCutoff);
  }
};

/// The motion a table prescribes. Throws InputError naming the table's file, line and column (a
/// missing column, an angle beyond ±150° from the first row, too few rows), or the setting at fault
/// (`settingsKey`, e.g. "driver.motion_table", in the message) for a cutoff the sampling cannot carry.
MotionProfile motionFromTable(const OpenSimTable& table, const MotionTableSettings& settings,
                              const std::string& settingsKey = "driver.motion_table");

}  // namespace ridersim::motion
