#pragma once
// The model-assembly stage: one Simbody MultibodySystem holding the vehicle (vehicle/vehicle_model.h)
// and, optionally, the driver as one rigid lump welded to the chassis; gravity along -y.
//
// A driver builder (the segmented driver) attaches its bodies to `vehicle().chassis()` using
// `vehicle().platformStance()` (where the feet stand) and `vehicle().gripStation(side)` (the grips),
// before the first call to restingState() (which realizes the topology). Controllers set the motor
// commands through `vehicle().motors()` and read `vehicle().sensors()`; outputs read
// `vehicle().tire(side).contact(state)`.

#include <algorithm>
#include <memory>
#include <vector>

#include "core/simbody.h"
#include "vehicle/vehicle_model.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim::model {

struct RigOptions {
  vehicle::VehicleModelOptions vehicle;
  /// Weld the driver, as one rigid body (bodies/vehicle.yaml `driver_lumped`), to the chassis.
  bool lumpedDriver = true;
};

class Rig {
 public:
  explicit Rig(const vehicle::VehicleSpec& spec, const RigOptions& options = {});
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::SimbodyMatterSubsystem& matter() { return matter_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }
  const vehicle::VehicleModel& vehicle() const { return *vehicle_; }
  vehicle::VehicleModel& updVehicle() { return *vehicle_; }

  bool hasLumpedDriver() const { return driver_.isInSubsystem(); }
  /// The rigid driver lump; its frame is parallel to the chassis with the origin at its COM.
  const SimTK::MobilizedBody& lumpedDriver() const { return driver_; }

  /// Realizes the topology (if needed) and returns a state (realized to Stage::Velocity) in which the
  /// vehicle stands upright on the ground with every tire at the static deflection of its share of
  /// the whole system's weight (two equal shares: the system is taken as laterally symmetric), moving
  /// forward at `forwardSpeed` [m/s] with the wheels rolling without slip at the loaded radius and the
  /// rotors turning N times faster than the wheels.
  SimTK::State restingState(double forwardSpeed = 0);

  /// The whole system's mass [kg] (vehicle, driver and anything attached); `state` at Stage::Instance.
  double totalMass(const SimTK::State& state) const { return matter_.calcSystemMass(state); }

  /// Declares `body` carried by the vehicle (a payload on the chassis: model/payload.h), so that the
  /// planar model of the vehicle alone (the riderless design) counts it with the chassis.
  void addVehicleBody(SimTK::MobilizedBodyIndex body) { vehicleBodies_.push_back(body); }
  bool carriedByVehicle(SimTK::MobilizedBodyIndex body) const {
    return std::find(vehicleBodies_.begin(), vehicleBodies_.end(), body) != vehicleBodies_.end();
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<vehicle::VehicleModel> vehicle_;
  SimTK::MobilizedBody driver_;
  std::vector<SimTK::MobilizedBodyIndex> vehicleBodies_;
};

}  // namespace ridersim::model
