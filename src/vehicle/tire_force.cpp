#include "vehicle/tire_force.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "vehicle/tire_envelope.h"

namespace ridersim::vehicle {

SimTK::Vec3 TireContact::force() const {
  return normalForce * normal + longitudinalForce * heading + lateralForce * lateral;
}

double TireContact::frictionUse() const {
  return normalForce > 0 && muStatic > 0 ? std::abs(longitudinalForce) / (muStatic * normalForce) : 0.0;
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

/// The tire set's law with the friction of a ground's zone. The friction curve keeps its slope at zero
/// slip and reaches the zone's mu_s at proportionally less slip: in the brush model of a tire the
/// longitudinal slip stiffness is the tread's (its bristles' stiffness over the contact length) and does
/// not depend on the road, while full sliding sets in at a slip proportional to mu (H. B. Pacejka,
/// Tire and Vehicle Dynamics, 3rd ed., section 3.2). Scaling mu alone would soften the tire in small
/// slip on a wet road by mu_wet/mu_dry and take its slip damping below the controller's wheel-speed
/// gain (src/vehicle/README.md, "Tire slip and the paper's gains"): the wheels would spin up at the first push.
TireLaw withFriction(const TireLaw& law, const ground::FrictionZone& zone) {
  TireSpec spec = law.spec();
  const double ratio = zone.muStatic / spec.muStatic;
  spec.muStatic = zone.muStatic;
  spec.muDynamic = zone.muDynamic;
  spec.vMuStatic *= ratio;
  spec.vMuDynamic *= ratio;
  return TireLaw(spec, law.wheelRadius(), law.switches());
}

/// Where a wheel touches the ground: the point, the normal, the deflection (no forces yet).
struct Touch {
  SimTK::Vec3 point, normal;
  double deflection = 0;
  bool edge = false;
  /// Enveloping an edge (tire_envelope.h): the deflection is the equivalent one, its rate follows from
  /// the centre's velocity, and the law's force is scaled by |dA/dC| / L_flat(d_eq) (1 on flat ground).
  bool enveloped = false;
  double loadScale = 1;
  std::vector<NormalLoadShare> loads;  ///< enveloping: the normal force's shares and their points

  static Touch at(const SimTK::Vec3& point, const SimTK::Vec3& normal, double deflection, bool edge) {
    Touch t;
    t.point = point;
    t.normal = normal;
    t.deflection = deflection;
    t.edge = edge;
    return t;
  }
};

}  // namespace

/// A lifted wheel's patch deflection decays with this time constant [s]: quickly against the
/// vehicle's motions, slowly against a 1 ms step.
constexpr double kLiftedRelaxationTime = 0.01;

class TireForce::Implementation : public SimTK::Force::Custom::Implementation {
 public:
  Implementation(SimTK::SubsystemIndex forces, const SimTK::MobilizedBody& wheel, const TireLaw& law,
                 double spinScale, std::shared_ptr<const ground::GroundProfile> ground)
      : forces_(forces), wheel_(wheel), law_(law), spinScale_(spinScale),
        ground_(ground ? std::move(ground) : std::make_shared<const ground::GroundProfile>()) {
    for (const ground::FrictionZone& zone : ground_->spec().frictionZones) zoneLaws_.push_back(withFriction(law_, zone));
    if (law_.spec().model == TireModel::Brush) brush_.emplace(law_.spec());
  }

  void realizeTopology(SimTK::State& s) const override {
    if (brush_) patchState_ = s.allocateZ(forces_, SimTK::Vector(2, 0.0));
  }

  const TireLaw& law() const { return law_; }

  std::vector<TireContact> contacts(const SimTK::State& s) const {
    std::vector<TireContact> out;
    for (const Touch& t : touches(wheel_.getBodyTransform(s))) out.push_back(contactAt(s, t));
    return out;
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const std::vector<TireContact> all = contacts(s);
    for (const TireContact& c : all) apply(s, c, bodyForces, mobilityForces);
    if (brush_) setPatchDeflectionRate(s, all);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    // Only the springs store energy; each deflection is a function of the wheel's position alone.
    double energy = 0;
    for (const Touch& t : touches(wheel_.getBodyTransform(s))) energy += law_.springEnergy(t.deflection);
    return energy;
  }

 private:
  /// Where the wheel at X_GW presses into the ground: on the smooth surface, or, with a sharp edge
  /// under it, one enveloping contact over the edge.
  std::vector<Touch> touches(const SimTK::Transform& X_GW) const {
    if (!ground_->flat()) {
      const SimTK::Vec3& C = X_GW.p();
      return enveloped(X_GW, ground_->edgesNear(C[0], C[2], law_.wheelRadius()));
    }
    return smooth(X_GW);
  }

  /// The smooth surface's contact, if the wheel presses into it.
  std::vector<Touch> smooth(const SimTK::Transform& X_GW) const {
    std::vector<Touch> out;
    if (std::optional<Touch> t = onSurface(X_GW)) out.push_back(*t);
    return out;
  }

  std::optional<Touch> onSurface(const SimTK::Transform& X_GW) const {
    const SimTK::Vec3 C = X_GW.p();
    // The sharp features as on the wheel centre's side: a wheel that has not crossed an edge stands on
    // the level before it (the edge itself is enveloped()'s).
    const ground::GroundPoint side{C[0], C[2]};
    ground::SurfacePlane plane = ground_->plane(C[0], C[2], side);
    SimTK::Vec3 P;
    for (int pass = 0; pass < (ground_->flat() ? 1 : 2); ++pass) {
      if (!lowestRimPoint(X_GW, law_.wheelRadius(), plane.normal, P)) return std::nullopt;
      if (!ground_->flat()) plane = ground_->plane(P[0], P[2], side);
    }
    if (!ground_->flat() && !lowestRimPoint(X_GW, law_.wheelRadius(), plane.normal, P)) return std::nullopt;
    const double deflection = SimTK::dot(plane.point - P, plane.normal);
    if (deflection <= 0) return std::nullopt;
    return Touch::at(P + deflection * plane.normal, plane.normal, deflection, false);
  }

  /// The wheel with edges within a radius of its centre: the ground's section by the wheel plane as
  /// straight pieces between the edges (sharp ones, and a ramp's foot and top, where only the slope
  /// changes), and one contact from the disk's overlap with it (tire_envelope.h), or, for a tire set
  /// with separate contact parts, one from each connected part of it (they differ only where the
  /// wheel stands on a level and an edge presses in apart from it). Without an edge cutting the
  /// section it is the smooth surface's contact: on a level before a kerb both give the same force.
  std::vector<Touch> enveloped(const SimTK::Transform& X_GW, const std::vector<ground::Edge>& edges) const {
    const double R = law_.wheelRadius();
    const SimTK::Vec3 C = X_GW.p(), axis = X_GW.R().z();
    SimTK::Vec3 heading = SimTK::cross(SimTK::Vec3(0, 1, 0), axis);
    if (heading.norm() < 1e-9) return {};  // lying on its side
    heading /= heading.norm();
    if (edges.empty()) return smooth(X_GW);
    const SimTK::Vec3 up = SimTK::cross(axis, heading);
    std::vector<SectionBreak> breaks;
    for (const ground::Edge& e : edges) {
      // The edge's face is the vertical plane m·X = offset, m = (cos, 0, -sin) across it. Rolling
      // exactly along it, the wheel plane never crosses it: the smooth surface's contact, on the
      // centre's side. Nearly along it the face crosses the section only next to the wheel's centre,
      // and the section below handles it (a threshold here would switch the force).
      const double across = e.cosine * heading[0] - e.sine * heading[2];  // m·heading
      if (std::abs(across) < 1e-9) continue;
      const double s = -e.distance(C[0], C[2]) / across;
      const double z = C[2] + s * heading[2];
      // It meets the wheel plane where s·(m·heading) + w·(m·up) = offset - m·C.
      if (std::abs(s) < R && z >= e.z0 && z <= e.z1)
        breaks.push_back({s, SimTK::Vec3(-e.cosine / across, 0, e.sine / across),
                          (e.cosine * up[0] - e.sine * up[2]) / across, !e.sharp});
    }
    if (breaks.empty()) return smooth(X_GW);
    std::sort(breaks.begin(), breaks.end(), [](const SectionBreak& a, const SectionBreak& b) { return a.s < b.s; });
    std::vector<SectionPiece> pieces;
    for (std::size_t k = 0; k <= breaks.size(); ++k) {
      const double begin = k == 0 ? -R : breaks[k - 1].s, end = k == breaks.size() ? R : breaks[k].s;
      const std::optional<SectionPiece> piece = sectionPiece(X_GW, heading, up, begin, end);
      if (!piece) return {};
      pieces.push_back(*piece);
    }
    const DiskOverlap overlap = overlapOfDisk(R, pieces, breaks);
    std::vector<Touch> out;
    const std::vector<OverlapRegion> parts =
        law_.spec().contactParts == ContactParts::Separate ? connectedParts(overlap) : std::vector<OverlapRegion>{};
    if (parts.size() <= 1) {
      std::vector<std::size_t> all(overlap.stretches.size());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
      const OverlapRegion whole{overlap.area, overlap.gradient, all, overlap.acrossBreak};
      if (std::optional<Touch> t = touchOf(X_GW, heading, up, overlap, whole)) out.push_back(*t);
      return out;
    }
    for (const OverlapRegion& region : parts)
      if (std::optional<Touch> t = touchOf(X_GW, heading, up, overlap, region)) out.push_back(*t);
    return out;
  }

  /// The contact of one connected part of the overlap: its equivalent deflection, its push along
  /// -dA/dC and its stretches' shares of it.
  std::optional<Touch> touchOf(const SimTK::Transform& X_GW, const SimTK::Vec3& heading, const SimTK::Vec3& up,
                               const DiskOverlap& overlap, const OverlapRegion& region) const {
    const double R = law_.wheelRadius();
    const SimTK::Vec3 C = X_GW.p(), axis = X_GW.R().z();
    const double gradient = region.gradient.norm();
    if (region.area <= 0 || gradient == 0) return std::nullopt;
    const EquivalentDeflection eq = equivalentDeflection(R, region.area);
    if (eq.chord <= 0) return std::nullopt;
    const SimTK::Vec3 n = -region.gradient / gradient;
    // The force's line of action through the centre (the pressure on a round tire is radial), at the
    // loaded radius: the point of the wheel that rolls on the effective plane.
    SimTK::Vec3 inPlane = n - SimTK::dot(n, axis) * axis;
    inPlane /= inPlane.norm();
    Touch t = Touch::at(C - (R - eq.deflection) * inPlane, n, eq.deflection, region.acrossBreak);
    t.enveloped = true;
    t.loadScale = gradient / eq.chord;
    for (std::size_t i : region.stretches) {
      const OverlapStretch& stretch = overlap.stretches[i];
      t.loads.push_back({C + stretch.s * heading + stretch.w * up, -stretch.gradient / gradient});
    }
    return t;
  }

  /// The ground between two breaks of the section (s from begin to end along the heading) as the
  /// tangent plane of that level at the rim's lowest point over it, cut by the wheel plane.
  std::optional<SectionPiece> sectionPiece(const SimTK::Transform& X_GW, const SimTK::Vec3& heading,
                                           const SimTK::Vec3& up, double begin, double end) const {
    const SimTK::Vec3 C = X_GW.p();
    const double middle = 0.5 * (begin + end);
    const ground::GroundPoint sideOf{C[0] + middle * heading[0], C[2] + middle * heading[2]};
    double s = std::clamp(0.0, begin, end);
    ground::SurfacePlane plane;
    for (int pass = 0; pass < 2; ++pass) {
      const SimTK::Vec3 at = C + s * heading;
      plane = ground_->plane(at[0], at[2], sideOf);
      SimTK::Vec3 P;
      if (!lowestRimPoint(X_GW, law_.wheelRadius(), plane.normal, P)) return std::nullopt;
      s = std::clamp(SimTK::dot(P - C, heading), begin, end);
    }
    const double rise = SimTK::dot(up, plane.normal);
    if (rise < 0.1) return std::nullopt;  // the wheel plane nearly parallel to the ground
    SectionPiece piece;
    piece.begin = begin;
    piece.end = end;
    // Points C + s·heading + w·up of the plane (X - G)·n = 0: w = -((C - G)·n + s·heading·n) / (up·n).
    piece.height = -SimTK::dot(C - plane.point, plane.normal) / rise;
    piece.slope = -SimTK::dot(heading, plane.normal) / rise;
    piece.heightGradient = -plane.normal / rise;
    return piece;
  }

  TirePair patchDeflection(const SimTK::State& s) const {
    const SimTK::Vector& z = s.getZ(forces_);
    return {z[patchState_], z[SimTK::ZIndex(patchState_ + 1)]};
  }

  /// dz/dt of the brush's patch deflection: the touching contact's (there is at most one), or a decay.
  void setPatchDeflectionRate(const SimTK::State& s, const std::vector<TireContact>& all) const {
    TirePair rate;
    if (all.empty()) {
      const TirePair z = patchDeflection(s);
      rate = {-z[0] / kLiftedRelaxationTime, -z[1] / kLiftedRelaxationTime};
    } else {
      rate = largestContact(all).patchDeflectionRate;
    }
    SimTK::Vector& zdot = s.updZDot(forces_);
    zdot[patchState_] = rate[0];
    zdot[SimTK::ZIndex(patchState_ + 1)] = rate[1];
  }

  /// F_x, F_y of the brush tire from the patch deflection; sets the contact's deflection and its rate.
  void brushForces(const SimTK::State& s, TireContact& c) const {
    c.patchDeflection = patchDeflection(s);
    c.patchDeflectionRate =
        brush_->deflectionRate(c.patchDeflection, {c.slipSpeed, c.lateralSlipSpeed}, c.forwardSpeed, c.muStatic);
    if (!law_.switches().friction) return;
    const TirePair f = brush_->force(c.patchDeflection, c.patchDeflectionRate, c.normalForce, c.muStatic);
    c.longitudinalForce = f[0];
    c.lateralForce = f[1];
  }

  TireContact contactAt(const SimTK::State& s, const Touch& t) const {
    TireContact c;
    c.touching = true;
    c.point = t.point;
    c.normal = t.normal;
    c.edge = t.edge;
    c.deflection = t.deflection;
    c.normalLoads = t.loads;
    c.frictionZone = ground_->flat() ? -1 : ground_->zoneAt(t.point[0], t.point[2]);
    const TireLaw& law = c.frictionZone < 0 ? law_ : zoneLaws_[static_cast<std::size_t>(c.frictionZone)];
    c.muStatic = law.spec().muStatic;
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
    // Enveloping: d_eq' = (dA/dt) / L_flat = -(|dA/dC| / L_flat)·(n·v_C), the centre's velocity.
    c.deflectionRate = t.enveloped ? -t.loadScale * SimTK::dot(wheel_.getBodyOriginVelocity(s), n)
                                   : -SimTK::dot(v, n);
    c.slipSpeed = SimTK::dot(v, c.heading);
    c.lateralSlipSpeed = SimTK::dot(v, c.lateral);
    c.forwardSpeed = SimTK::dot(wheel_.getBodyOriginVelocity(s), c.heading);
    c.slipAngle = law.slipAngle(c.lateralSlipSpeed, c.forwardSpeed);
    c.rollingSpeed = -SimTK::dot(omega, axis) * law.wheelRadius();

    c.normalForce = t.loadScale * law.normalForce(c.deflection, c.deflectionRate);
    if (brush_) {
      brushForces(s, c);
    } else {
      c.longitudinalForce = law.longitudinalForce(c.slipSpeed, c.normalForce);
      c.lateralForce = law.lateralForce(c.slipAngle, c.normalForce);
    }
    c.rollingMoment = law.rollingMoment(c.normalForce, c.rollingSpeed);
    return c;
  }

  void apply(const SimTK::State& s, const TireContact& c, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
             SimTK::Vector& mobilityForces) const {
    if (c.normalLoads.empty()) {
      wheel_.applyForceToBodyPoint(s, c.stationOnWheel, c.force(), bodyForces);
    } else {
      // The spring's pressure over the edge's stretches, friction at Q; the stretches' moment about the
      // axle vanishes (the overlap does not change as the wheel spins), so the spin sees friction only.
      for (const NormalLoadShare& load : c.normalLoads)
        wheel_.applyForceToBodyPoint(s, wheel_.findStationAtGroundPoint(s, load.point), c.normalForce * load.share,
                                     bodyForces);
      wheel_.applyForceToBodyPoint(s, c.stationOnWheel, c.longitudinalForce * c.heading + c.lateralForce * c.lateral,
                                   bodyForces);
    }
    const SimTK::UnitVec3 axis(wheel_.getBodyRotation(s).z());
    wheel_.applyBodyTorque(s, c.torque(axis), bodyForces);
    if (spinScale_ == 1) return;
    // The moment about the axle does work on the true wheel's spin, spinScale_ of the body's: take the
    // rest back through the pin (its generalized force per unit moment along +z is -1).
    const SimTK::Vec3 r = c.point - wheel_.getBodyTransform(s).p();
    const double aboutAxle = ~(r % c.force() + c.torque(axis)) * axis;
    wheel_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), (1 - spinScale_) * aboutAxle, mobilityForces);
  }

  SimTK::SubsystemIndex forces_;  ///< the force subsystem, which holds the brush's patch deflection
  SimTK::MobilizedBody wheel_;
  TireLaw law_;
  std::optional<BrushTire> brush_;  ///< set for a brush tire set
  mutable SimTK::ZIndex patchState_;  ///< the first of its two z (allocated at realizeTopology)
  double spinScale_ = 1;
  std::shared_ptr<const ground::GroundProfile> ground_;
  std::vector<TireLaw> zoneLaws_;  ///< law_ with each friction zone's mu, indexed like the zones
};

TireForce::TireForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheel,
                     const TireLaw& law, double spinScale, std::shared_ptr<const ground::GroundProfile> ground)
    : SimTK::Force::Custom(forces, new Implementation(forces.getMySubsystemIndex(), wheel, law, spinScale,
                                                      std::move(ground))) {}

const TireForce::Implementation& TireForce::impl() const {
  return static_cast<const Implementation&>(getImplementation());
}

std::vector<TireContact> TireForce::contacts(const SimTK::State& state) const { return impl().contacts(state); }

TireContact largestContact(const std::vector<TireContact>& contacts) {
  TireContact largest;
  for (const TireContact& c : contacts)
    if (!largest.touching || c.normalForce > largest.normalForce) largest = c;
  return largest;
}

double totalLoad(const std::vector<TireContact>& contacts) {
  double sum = 0;
  for (const TireContact& c : contacts) sum += c.normalForce;
  return sum;
}

TireContact TireForce::contact(const SimTK::State& state) const { return largestContact(contacts(state)); }

double TireForce::load(const SimTK::State& state) const { return totalLoad(contacts(state)); }

const TireLaw& TireForce::law() const { return impl().law(); }

}  // namespace ridersim::vehicle
