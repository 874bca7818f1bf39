#pragma once
// Names for the rig's bodies and generalized coordinates, as the outputs write them (states.csv's
// columns, driver.osim's bodies).

#include <string>
#include <vector>

#include "model/attached_driver.h"
#include "model/rig.h"

namespace ridersim::model {

/// The name of every mobilized body of the rig, indexed by MobilizedBodyIndex: "ground", "chassis",
/// "wheel_left"/"wheel_right", "rotor_left"/"rotor_right" (with rotor bodies), the driver's
/// (AttachedDriver::bodies()), "payload_1", ... for `payloads`, "body_<index>" for any other.
std::vector<std::string> bodyNames(const Rig& rig, const AttachedDriver& driver,
                                   const std::vector<SimTK::MobilizedBodyIndex>& payloads = {});

/// The name of every generalized coordinate q, indexed by QIndex: "<body>_<coordinate>[_<unit>]", the
/// coordinates of the body's mobilizer in its parent (a body's q are its own joint's):
///   Pin            <body>_angle_rad
///   Ball, Free     <body>_qw, _qx, _qy, _qz (the rotation quaternion, unit length, no unit)
///   Free           then <body>_x_m, _y_m, _z_m (the origin in the parent frame)
/// and <body>_q<k> for a mobilizer of another kind. `state` is realized to Stage::Model.
std::vector<std::string> coordinateNames(const Rig& rig, const std::vector<std::string>& bodies,
                                         const SimTK::State& state);

}  // namespace ridersim::model
