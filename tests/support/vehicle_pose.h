#pragma once
// Shared by the tests of the controller and the run's handlers: a way to put a Rig's vehicle into a
// chosen planar state, so that a handler can be called directly on a state whose sensor readings the
// test knows by construction.

#include "core/simbody.h"
#include "model/rig.h"

namespace ridersim::test {

/// The vehicle's planar state as the controller defines it (src/model/README.md, "Frames and units"): chassis
/// pitch theta and the wheels' rotation relative to the chassis, both positive forward, plus the yaw
/// rate (positive turning left). SI: rad, rad/s.
struct VehiclePose {
  double pitch = 0;       ///< theta
  double pitchRate = 0;   ///< theta'
  double wheelAngle = 0;  ///< both wheels, relative to the chassis (what the encoders measure / N)
  double wheelRate = 0;   ///< both wheels, relative to the chassis
  double yawRate = 0;     ///< about the chassis' y axis
};

/// Sets the chassis orientation (pitch only: no yaw, no roll) and angular velocity and both wheels
/// (and rotors, if they are bodies) of `state` to `pose`, leaving the chassis' position and linear
/// velocity as they are; realizes `state` to Stage::Velocity.
///
/// Conventions of vehicle/vehicle_sensors.h: pitch is a rotation about -z, and the gyro reads in the
/// chassis frame (pitch rate -w_z, yaw rate w_y), so the angular velocity is given in the chassis
/// frame and rotated to Ground. With the default reduced drivetrain a wheel body's coordinate is
/// s = wheelSpinScale() times the wheel's angle (vehicle/vehicle_model.h, ReducedDrivetrain).
inline void setPose(const model::Rig& rig, SimTK::State& state, const VehiclePose& pose) {
  const vehicle::VehicleModel& v = rig.vehicle();
  const SimTK::Rotation R_GC(-pose.pitch, SimTK::ZAxis);
  v.chassis().setQToFitRotation(state, R_GC);
  v.chassis().setUToFitAngularVelocity(state, R_GC * SimTK::Vec3(0, pose.yawRate, -pose.pitchRate));
  for (Side side : kBothSides) {
    v.wheel(side).setOneQ(state, SimTK::MobilizerQIndex(0), v.wheelSpinScale() * pose.wheelAngle);
    v.wheel(side).setOneU(state, SimTK::MobilizerUIndex(0), v.wheelSpinScale() * pose.wheelRate);
    if (v.hasRotorBodies()) {
      v.rotor(side).setOneQ(state, SimTK::MobilizerQIndex(0), v.gearRatio() * pose.wheelAngle);
      v.rotor(side).setOneU(state, SimTK::MobilizerUIndex(0), v.gearRatio() * pose.wheelRate);
    }
  }
  rig.system().realize(state, SimTK::Stage::Velocity);
}

}  // namespace ridersim::test
