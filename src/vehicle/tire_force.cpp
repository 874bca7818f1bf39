#include "vehicle/tire_force.h"

#include <cmath>
#include <optional>

namespace ridersim {

SimTK::Vec3 TireContact::force() const {
  return normalForce * normal + longitudinalForce * heading + lateralForce * lateral;
}

SimTK::Vec3 TireContact::torque(const SimTK::UnitVec3& spinAxis) const {
  // Forward rolling is a spin about -a, so the resisting moment points along +a.
  return rollingMoment * SimTK::Vec3(spinAxis);
}

namespace {

/// The lowest point, toward a surface of normal n, of the undeformed rim of a wheel at X_GW spinning
/// about its z axis, or false for a wheel lying on that surface (no lowest rim point: it no longer
/// rolls on its tire).
bool lowestRimPoint(const SimTK::Transform& X_GW, double radius, const SimTK::Vec3& n, SimTK::Vec3& lowest) {
  const SimTK::Vec3 axis = X_GW.R().z();
  const SimTK::Vec3 down = -n + SimTK::dot(axis, n) * axis;
  if (down.norm() < 1e-9) return false;
  lowest = X_GW.p() + radius * (down / down.norm());
  return true;
}

/// The tire set's law with the friction of a ground's zone.
TireLaw withFriction(const TireLaw& law, const ground::FrictionZone& zone) {
  TireSpec spec = law.spec();
  spec.muStatic = zone.muStatic;
  spec.muDynamic = zone.muDynamic;
  return TireLaw(spec, law.wheelRadius(), law.switches());
}

/// Where a wheel touches the ground: the point, the normal, the deflection (no forces yet).
struct Touch {
  SimTK::Vec3 point, normal;
  double deflection = 0;
  bool edge = false;
};

}  // namespace

class TireForce::Implementation : public SimTK::Force::Custom::Implementation {
 public:
  Implementation(const SimTK::MobilizedBody& wheel, const TireLaw& law, double spinScale,
                 std::shared_ptr<const ground::GroundProfile> ground)
      : wheel_(wheel), law_(law), spinScale_(spinScale),
        ground_(ground ? std::move(ground) : std::make_shared<const ground::GroundProfile>()) {
    for (const ground::FrictionZone& zone : ground_->spec().frictionZones) zoneLaws_.push_back(withFriction(law_, zone));
  }

  const TireLaw& law() const { return law_; }

  std::vector<TireContact> contacts(const SimTK::State& s) const {
    std::vector<TireContact> out;
    for (const Touch& t : touches(wheel_.getBodyTransform(s))) out.push_back(contactAt(s, t));
    return out;
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    for (const TireContact& c : contacts(s)) apply(s, c, bodyForces, mobilityForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    // Only the springs store energy; each deflection is a function of the wheel's position alone.
    double energy = 0;
    for (const Touch& t : touches(wheel_.getBodyTransform(s))) energy += law_.springEnergy(t.deflection);
    return energy;
  }

 private:
  /// The surfaces the wheel at X_GW presses into: the smooth ground's, then any edge's.
  std::vector<Touch> touches(const SimTK::Transform& X_GW) const {
    std::vector<Touch> out;
    if (std::optional<Touch> t = onSurface(X_GW)) out.push_back(*t);
    if (!ground_->flat()) {
      const double R = law_.wheelRadius(), cx = X_GW.p()[0];
      for (const ground::Edge& e : ground_->edgesBetween(cx - R, cx + R))
        if (std::optional<Touch> t = onEdge(X_GW, e)) out.push_back(*t);
    }
    return out;
  }

  std::optional<Touch> onSurface(const SimTK::Transform& X_GW) const {
    const SimTK::Vec3 C = X_GW.p();
    // The sharp features as on the wheel centre's side: a wheel that has not crossed an edge stands on
    // the level before it (the edge itself is onEdge's).
    ground::SurfacePlane plane = ground_->plane(C[0], C[2], C[0]);
    SimTK::Vec3 P;
    for (int pass = 0; pass < (ground_->flat() ? 1 : 2); ++pass) {
      if (!lowestRimPoint(X_GW, law_.wheelRadius(), plane.normal, P)) return std::nullopt;
      if (!ground_->flat()) plane = ground_->plane(P[0], P[2], C[0]);
    }
    if (!ground_->flat() && !lowestRimPoint(X_GW, law_.wheelRadius(), plane.normal, P)) return std::nullopt;
    const double deflection = SimTK::dot(plane.point - P, plane.normal);
    if (deflection <= 0) return std::nullopt;
    return Touch{P + deflection * plane.normal, plane.normal, deflection, false};
  }

  std::optional<Touch> onEdge(const SimTK::Transform& X_GW, const ground::Edge& e) const {
    const SimTK::Vec3 C = X_GW.p(), axis = X_GW.R().z();
    // Only from the lower side: on the higher one the wheel stands on the top surface (onSurface).
    if ((C[0] - e.x) * e.lowerSide <= 0) return std::nullopt;
    // The corner line near the wheel, E(z) = E0 + (z - z_C)·t with t = (0, c, 1) (c the cross slope), and
    // its point nearest to the wheel centre: the contact force along C - E is then a central force, the
    // gradient of the spring's energy in the centre's position (a corner pierced obliquely by the wheel
    // plane would push sideways on the line and do work around a loop).
    const SimTK::Vec3 E0 = ground_->corner(e, C[2]);
    const SimTK::Vec3 t(0, ground_->crossSlope(e.x), 1);
    const double along = SimTK::dot(C - E0, t) / SimTK::dot(t, t);
    if (std::abs(SimTK::dot(t, axis)) < 0.1 * t.norm()) return std::nullopt;  // rolling along the edge
    const double z = C[2] + along;
    if (z < e.z0 || z > e.z1) return std::nullopt;
    const SimTK::Vec3 E = E0 + along * t;
    const SimTK::Vec3 r = C - E;
    const double distance = r.norm(), deflection = law_.wheelRadius() - distance;
    if (deflection <= 0 || distance == 0) return std::nullopt;
    return Touch{E, r / distance, deflection, true};
  }

  TireContact contactAt(const SimTK::State& s, const Touch& t) const {
    TireContact c;
    c.touching = true;
    c.point = t.point;
    c.normal = t.normal;
    c.edge = t.edge;
    c.deflection = t.deflection;
    c.frictionZone = ground_->flat() ? -1 : ground_->zoneAt(t.point[0], t.point[2]);
    const TireLaw& law = c.frictionZone < 0 ? law_ : zoneLaws_[static_cast<std::size_t>(c.frictionZone)];
    const SimTK::Transform& X_GW = wheel_.getBodyTransform(s);
    const SimTK::Vec3 axis = X_GW.R().z();
    const SimTK::Vec3& n = t.normal;
    c.stationOnWheel = wheel_.findStationAtGroundPoint(s, c.point);
    const SimTK::Vec3 heading = SimTK::cross(n, axis);
    c.heading = heading / heading.norm();
    c.lateral = SimTK::cross(c.heading, n);
    // The true wheel's angular velocity: the body's, less the part of its spin it carries for the rotor.
    // The pin turns the body about -z (forward rolling positive), its rate u.
    const double u = wheel_.getOneU(s, SimTK::MobilizerUIndex(0));
    const SimTK::Vec3 omega = wheel_.getBodyAngularVelocity(s) + (1 - spinScale_) * u * axis;
    const SimTK::Vec3 v = wheel_.getBodyOriginVelocity(s) + omega % (c.point - X_GW.p());
    c.deflectionRate = -SimTK::dot(v, n);
    c.slipSpeed = SimTK::dot(v, c.heading);
    c.lateralSlipSpeed = SimTK::dot(v, c.lateral);
    c.forwardSpeed = SimTK::dot(wheel_.getBodyOriginVelocity(s), c.heading);
    c.slipAngle = law.slipAngle(c.lateralSlipSpeed, c.forwardSpeed);
    c.rollingSpeed = -SimTK::dot(omega, axis) * law.wheelRadius();

    c.normalForce = law.normalForce(c.deflection, c.deflectionRate);
    c.longitudinalForce = law.longitudinalForce(c.slipSpeed, c.normalForce);
    c.lateralForce = law.lateralForce(c.slipAngle, c.normalForce);
    c.rollingMoment = law.rollingMoment(c.normalForce, c.rollingSpeed);
    return c;
  }

  void apply(const SimTK::State& s, const TireContact& c, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
             SimTK::Vector& mobilityForces) const {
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

  SimTK::MobilizedBody wheel_;
  TireLaw law_;
  double spinScale_ = 1;
  std::shared_ptr<const ground::GroundProfile> ground_;
  std::vector<TireLaw> zoneLaws_;  ///< law_ with each friction zone's mu, indexed like the zones
};

TireForce::TireForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheel,
                     const TireLaw& law, double spinScale, std::shared_ptr<const ground::GroundProfile> ground)
    : SimTK::Force::Custom(forces, new Implementation(wheel, law, spinScale, std::move(ground))) {}

const TireForce::Implementation& TireForce::impl() const {
  return static_cast<const Implementation&>(getImplementation());
}

std::vector<TireContact> TireForce::contacts(const SimTK::State& state) const { return impl().contacts(state); }

TireContact TireForce::contact(const SimTK::State& state) const {
  TireContact largest;
  for (const TireContact& c : contacts(state))
    if (!largest.touching || c.normalForce > largest.normalForce) largest = c;
  return largest;
}

double TireForce::load(const SimTK::State& state) const {
  double sum = 0;
  for (const TireContact& c : contacts(state)) sum += c.normalForce;
  return sum;
}

const TireLaw& TireForce::law() const { return impl().law(); }

}  // namespace ridersim
