#include "model/rig.h"

namespace ridersim::model {

namespace {

SimTK::Body::Rigid driverLumpBody(const vehicle::DriverLumpSpec& d) {
  return SimTK::Body::Rigid(SimTK::MassProperties(
      d.mass, SimTK::Vec3(0), SimTK::Inertia(SimTK::Vec3(d.rollInertia, d.yawInertia, d.inertia))));
}

}  // namespace

Rig::Rig(const vehicle::VehicleSpec& spec, const RigOptions& options) : matter_(system_), forces_(system_) {
  SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, spec.gravity);
  vehicle_ = std::make_unique<vehicle::VehicleModel>(spec, matter_, forces_, options.vehicle);
  if (options.lumpedDriver) {
    // The driver stands over the axle: with the chassis COM on the vehicle's x = 0 too, the lumped
    // COM is over the axle when upright, where a balancing vehicle settles.
    const SimTK::Vec3 com(0, spec.driverLump.comAboveAxle, 0);
    driver_ = SimTK::MobilizedBody::Weld(vehicle_->updChassis(), SimTK::Transform(com),
                                         driverLumpBody(spec.driverLump), SimTK::Transform());
  }
}

SimTK::State Rig::restingState(double forwardSpeed) {
  SimTK::State state = system_.realizeTopology();
  system_.realize(state, SimTK::Stage::Instance);

  const vehicle::VehicleModel& v = *vehicle_;
  const double wheelLoad = totalMass(state) * v.spec().gravity / 2;
  const double loadedRadius = v.spec().wheel.radius - v.tireLaw().staticDeflection(wheelLoad);
  v.chassis().setQToFitTranslation(state, SimTK::Vec3(0, loadedRadius, 0));
  v.chassis().setUToFitLinearVelocity(state, SimTK::Vec3(forwardSpeed, 0, 0));
  const double wheelSpeed = forwardSpeed / loadedRadius;
  for (Side side : kBothSides) {
    v.wheel(side).setOneU(state, SimTK::MobilizerUIndex(0), v.wheelSpinScale() * wheelSpeed);
    if (v.hasRotorBodies()) v.rotor(side).setOneU(state, SimTK::MobilizerUIndex(0), v.gearRatio() * wheelSpeed);
  }
  system_.realize(state, SimTK::Stage::Velocity);
  return state;
}

}  // namespace ridersim::model
