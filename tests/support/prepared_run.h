#pragma once
// Shared by the unit tests of a run's event handlers (tests/control, tests/sim): a shipped scenario
// prepared exactly as `ridersim run` prepares it (the model, the gains designed on it, the handlers),
// and a way to put its vehicle into a chosen state, so that a handler can be called directly on a
// state whose sensor readings the test knows by construction.
//
// Why a prepared run and not a bare Rig: the handlers under test are then the ones a run uses, with
// the settings prepareRun() derives from the scenario (gains, rolling radius, braking deceleration),
// and the controller memory lives in the model's forces as it does in a run. Scenario A (rigid driver)
// is the cheapest model: no loops, a few bodies, prepared in a fraction of a second.

#include <memory>
#include <string>
#include <vector>

#include "core/paths.h"
#include "core/simbody.h"
#include "sim/run_stages.h"
#include "scenario/scenario_loader.h"

namespace ridersim::test {

/// The shipped scenario `scenarios/<name>.yaml`, with `overrides` (as `--set`), prepared for one run.
inline std::unique_ptr<PreparedRun> prepareShipped(const std::string& name,
                                                   const std::vector<ScenarioOverride>& overrides = {}) {
  return prepareRun(loadScenario(dataPath("scenarios/" + name + ".yaml"), overrides).scenario);
}

/// The vehicle's planar state as the controller defines it (README, "Frames and units"): chassis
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
inline void setPose(const Rig& rig, SimTK::State& state, const VehiclePose& pose) {
  const VehicleModel& v = rig.vehicle();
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
