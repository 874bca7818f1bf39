#pragma once
// Reads a motions/ file into a MotionProfile.
//
// Layout (angles in degrees of flexion from the reference posture, times in seconds):
//   description: text
//   joints:
//     knee:                 # both sides; or knee_left / knee_right for one side
//       - hold: {duration_s: 2}
//       - smooth_step: {duration_s: 0.4, to_deg: 30}
//       - ramp: {duration_s: 2, to_deg: 10, blend_s: 0.3}      # blend_s optional (20 % of duration)
//       - sine: {duration_s: 8, amplitude_deg: 10, period_s: 2, phase_deg: 0, fade_s: 1}
//       - table: {time_s: [0, 1, 2], angle_deg: [30, 35, 30]}  # first angle = the angle reached so far
// Joints that are not listed hold the reference posture.
//
// A file ending in .mot or .sto is an OpenSim table of joint angles instead (table_motion.h).

#include <string>

#include "motion/motion_profile.h"
#include "motion/table_motion.h"

namespace ridersim::motion {

/// Throws InputError listing every problem of the file. `table` says how an OpenSim table drives the
/// joints (unused for a YAML motion).
MotionProfile loadMotionProfile(const std::string& file, const MotionTableSettings& table = {});
MotionProfile parseMotionProfile(const std::string& text, const std::string& name);

}  // namespace ridersim::motion
