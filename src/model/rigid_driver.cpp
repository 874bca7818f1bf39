#include "model/rigid_driver.h"

#include <stdexcept>

namespace ridersim {

RigidDriver::RigidDriver(const Rig& rig) : body_(rig.lumpedDriver()) {
  if (!rig.hasLumpedDriver()) throw std::logic_error("RigidDriver needs a Rig with a lumped driver");
}

double RigidDriver::mass() const {
  return body_.getDefaultMassProperties().getMass();
}

SimTK::Vec3 RigidDriver::centerOfMass(const SimTK::State& state) const {
  return body_.findMassCenterLocationInGround(state);
}

ContactForces RigidDriver::contactForces(const SimTK::State& state) const {
  // The weld pushes on the driver with F; the driver pushes on the chassis with -F.
  const SimTK::Vec3 onDriver = body_.findMobilizerReactionOnBodyAtMInGround(state)[1];
  ContactForces f;
  f.feet[0] = f.feet[1] = -0.5 * onDriver;
  return f;
}

}  // namespace ridersim
