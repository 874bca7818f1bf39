#pragma once
// DismountSupport: where a rider who steps off goes. The model has no contact between the rider and
// the ground or the vehicle, so once the feet and hands are released (step_off.h) the driver's tree
// would fall freely. This force element stands in for the rider's own legs on the ground and balance:
// a stiff spring-damper on the pelvis (translation and orientation) toward an anchor frame,
//  - Off until the rider starts to leave;
//  - OnPlatform while one foot is still on the vehicle: the anchor is the pelvis's pose at that time,
//    fixed to the platform, and the reaction acts on the platform (the rider balances on the foot
//    still standing there, so the vehicle carries the rider as before);
//  - OnGround once both feet are off: the anchor is the pelvis's pose then, fixed in Ground, moving
//    back (away from the vehicle's forward axis) by `stepBack` and down by the platform's height over
//    `stepDuration` (a smooth step, 3s² - 2s³), so the rider ends standing behind the vehicle. The
//    rider's weight is carried at its COM from then on (the legs push on the ground), so the spring
//    holds only the deviation. Nothing acts on the vehicle.
// It is a plausible stand-in, not a model of stepping: its only job is that the riderless vehicle
// is not disturbed by a falling body and the outputs show a rider who ends behind it.

#include <functional>

#include "core/force_memory.h"
#include "core/simbody.h"
#include "driver/step_off_spec.h"

namespace ridersim::driver {

class DismountSupport : public SimTK::Force::Custom::Implementation {
 public:
  enum class Phase { Off, OnPlatform, OnGround };

  /// `com` is the rider's whole-body COM in Ground (Stage::Position); `weight` its weight [N];
  /// `X_PS` the stance frame in the platform frame (origin on the standing surface, x forward).
  DismountSupport(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                  SimTK::MobilizedBodyIndex pelvis, SimTK::MobilizedBodyIndex platform, SimTK::Transform X_PS,
                  std::function<SimTK::Vec3(const SimTK::State&)> com, double weight, StepOffSpec spec);

  Phase phase(const SimTK::State& state) const;
  /// The fastest decay rate of its dampers on the pelvis alone [1/s] (an explicit step must resolve it).
  double fastestDampingRate() const;
  /// Holds the pelvis where it is, relative to the platform (Stage::Position).
  void holdOnPlatform(SimTK::State& state) const;
  /// Takes the rider onto the ground: anchor at the pelvis's pose now, then back and down (Position).
  void stepDown(SimTK::State& state) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  void realizeTopology(SimTK::State& state) const override;

 private:
  struct Memory {
    Phase phase = Phase::Off;
    SimTK::Transform X_anchor;  ///< OnPlatform: in the platform frame; OnGround: in Ground at start
    double start = 0;           ///< OnGround: when the step began [s]
    SimTK::Vec3 path{0};        ///< OnGround: the anchor's whole displacement [m, Ground]
  };
  /// The anchor's pose, velocity and angular velocity in Ground.
  struct Anchor {
    SimTK::Transform X_GA;
    SimTK::Vec3 velocity{0}, angularVelocity{0};
  };
  Anchor anchor(const SimTK::State& state) const;
  /// The spring-damper's load on the pelvis: moment, force at the pelvis origin (Ground).
  SimTK::SpatialVec springLoad(const SimTK::State& state, const Anchor& a) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBodyIndex pelvis_, platform_;
  SimTK::Transform X_PS_;
  std::function<SimTK::Vec3(const SimTK::State&)> com_;
  double weight_;
  StepOffSpec spec_;
  ForceMemory<Memory> memory_;
};

}  // namespace ridersim::driver
