#pragma once
// driver.osim: a run's driver and vehicle as an OpenSim model, so that a run opens in the OpenSim GUI
// and its driver_motion.mot (every coordinate) or joint_angles.mot (the chassis attitude and the
// prescribed joints) animates it (File > Open Model, then File > Load Motion).
//
// Format: OpenSim 4.0 (`<OpenSimDocument Version="40000">`), which OpenSim 4.0 to 4.5 read. The model
// mirrors the Simbody tree of the run one body for one body, with each body's mass, centre of mass
// and central inertia as Simbody holds them, and its default pose the run's first recorded
// configuration:
//  - the chassis: a CustomJoint to ground with the coordinates chassis_yaw, chassis_pitch,
//    chassis_roll (body-fixed Y, -Z, X rotations: the IMU's angles, so joint_angles.mot's columns drive
//    them) and chassis_x, chassis_y, chassis_z;
//  - wheels and rotors: PinJoints in the chassis (`<body>_angle`);
//  - the driver's elbow, hip and knee: PinJoints whose coordinate is the anatomical flexion, named as
//    joint_angles.mot's columns (`knee_left_flexion`, degrees in the file); the left leg is built
//    from the foot up, as in ridersim (its joints' parent is the distal segment), which OpenSim allows;
//  - the driver's ball joints (ankles, lumbar, neck, head, shoulders, wrists): CustomJoints with three
//    rotations about the proximal-side body's x, y, z at the joint centre (`lumbar_rx`, ...), zero in
//    the first configuration;
//  - the feet (welded to the platform), payloads and a rigid driver: WeldJoints.
// driver_motion.mot holds every one of these coordinates over the run (the ball joints' rotations, the
// chassis' place), so that the GUI replays the whole configuration as the run had it.
// The right leg's loop closure at the ankle and the hands' grip springs are not in the model: OpenSim's
// GUI plays coordinates back without them (the right foot follows its leg).

#include <string>
#include <vector>

#include "core/simbody.h"
#include "model/attached_driver.h"
#include "model/rig.h"
#include "report/mot_writer.h"
#include "sim/run_traces.h"

namespace ridersim::outputs {

/// The model document (XML text). `state` holds the configuration to take as the default pose, realized
/// to Stage::Position; `payloads` are the payload bodies (named payload_1, ...).
std::string openSimModel(const model::Rig& rig, const model::AttachedDriver& driver,
                         const std::vector<SimTK::MobilizedBodyIndex>& payloads, const SimTK::State& state,
                         const std::string& name);

/// Every coordinate of openSimModel()'s model at each configuration (driver_motion.mot): time, then
/// the coordinates in the model's order, degrees for rotations and metres for the chassis' place.
report::MotTable openSimMotion(const model::Rig& rig, const model::AttachedDriver& driver,
                               const std::vector<SimTK::MobilizedBodyIndex>& payloads, const SimTK::State& state,
                               const std::vector<sim::RecordedConfiguration>& configurations);

}  // namespace ridersim::outputs
