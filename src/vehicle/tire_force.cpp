#include "vehicle/tire_force.h"

#include <cmath>

namespace ridersim {

SimTK::Vec3 TireContact::force() const {
  return normalForce * SimTK::Vec3(0, 1, 0) + longitudinalForce * heading + lateralForce * lateral;
}

SimTK::Vec3 TireContact::torque(const SimTK::UnitVec3& spinAxis) const {
  // Forward rolling is a spin about -a, so the resisting moment points along +a.
  return rollingMoment * SimTK::Vec3(spinAxis);
}

namespace {

/// The lowest point of the undeformed rim of a wheel at X_GW spinning about its z axis, or false for a
/// wheel lying flat (no lowest rim point: it no longer rolls on its tire).
bool lowestRimPoint(const SimTK::Transform& X_GW, double radius, SimTK::Vec3& lowest) {
  const SimTK::Vec3 axis = X_GW.R().z();
  const SimTK::Vec3 down = SimTK::Vec3(0, -1, 0) + axis[1] * axis;
  if (down.norm() < 1e-9) return false;
  lowest = X_GW.p() + radius * (down / down.norm());
  return true;
}

}  // namespace

class TireForce::Implementation : public SimTK::Force::Custom::Implementation {
 public:
  Implementation(const SimTK::MobilizedBody& wheel, const TireLaw& law, double spinScale)
      : wheel_(wheel), law_(law), spinScale_(spinScale) {}

  const TireLaw& law() const { return law_; }

  TireContact contact(const SimTK::State& s) const {
    TireContact c;
    const SimTK::Transform& X_GW = wheel_.getBodyTransform(s);
    SimTK::Vec3 P;
    if (!lowestRimPoint(X_GW, law_.wheelRadius(), P)) return c;
    c.deflection = -P[1];
    if (c.deflection <= 0) return c;

    c.touching = true;
    const SimTK::Vec3 axis = X_GW.R().z();
    const SimTK::Vec3 up(0, 1, 0);
    c.point = P + c.deflection * up;
    c.stationOnWheel = wheel_.findStationAtGroundPoint(s, c.point);
    const SimTK::Vec3 heading = SimTK::cross(up, axis);
    c.heading = heading / heading.norm();
    c.lateral = SimTK::cross(c.heading, up);
    // The true wheel's angular velocity: the body's, less the part of its spin it carries for the rotor.
    // The pin turns the body about -z (forward rolling positive), its rate u.
    const double u = wheel_.getOneU(s, SimTK::MobilizerUIndex(0));
    const SimTK::Vec3 omega = wheel_.getBodyAngularVelocity(s) + (1 - spinScale_) * u * axis;
    const SimTK::Vec3 v = wheel_.getBodyOriginVelocity(s) + omega % (c.point - X_GW.p());
    c.deflectionRate = -v[1];
    c.slipSpeed = SimTK::dot(v, c.heading);
    c.lateralSlipSpeed = SimTK::dot(v, c.lateral);
    c.forwardSpeed = SimTK::dot(wheel_.getBodyOriginVelocity(s), c.heading);
    c.slipAngle = law_.slipAngle(c.lateralSlipSpeed, c.forwardSpeed);
    c.rollingSpeed = -SimTK::dot(omega, axis) * law_.wheelRadius();

    c.normalForce = law_.normalForce(c.deflection, c.deflectionRate);
    c.longitudinalForce = law_.longitudinalForce(c.slipSpeed, c.normalForce);
    c.lateralForce = law_.lateralForce(c.slipAngle, c.normalForce);
    c.rollingMoment = law_.rollingMoment(c.normalForce, c.rollingSpeed);
    return c;
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const TireContact c = contact(s);
    if (!c.touching) return;
    wheel_.applyForceToBodyPoint(s, c.stationOnWheel, c.force(), bodyForces);
    const SimTK::UnitVec3 axis(wheel_.getBodyRotation(s).z());
    wheel_.applyBodyTorque(s, c.torque(axis), bodyForces);
    if (spinScale_ == 1) return;
    // The moment about the axle does work on the true wheel's spin, spinScale_ of the body's: take the
    // rest back through the pin (its generalized force per unit moment along +z is -1).
    const SimTK::Vec3 r = c.point - wheel_.getBodyTransform(s).p();
    const double aboutAxle = ~(r % c.force() + c.torque(axis)) * axis;
    wheel_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), (1 - spinScale_) * aboutAxle, mobilityForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    // Only the spring stores energy; the deflection is a function of the wheel's position alone.
    SimTK::Vec3 P;
    if (!lowestRimPoint(wheel_.getBodyTransform(s), law_.wheelRadius(), P)) return 0;
    return law_.springEnergy(-P[1]);
  }

 private:
  SimTK::MobilizedBody wheel_;
  TireLaw law_;
  double spinScale_ = 1;
};

TireForce::TireForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheel,
                     const TireLaw& law, double spinScale)
    : SimTK::Force::Custom(forces, new Implementation(wheel, law, spinScale)) {}

const TireForce::Implementation& TireForce::impl() const {
  return static_cast<const Implementation&>(getImplementation());
}

TireContact TireForce::contact(const SimTK::State& state) const { return impl().contact(state); }

const TireLaw& TireForce::law() const { return impl().law(); }

}  // namespace ridersim
