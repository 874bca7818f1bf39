#include "vehicle/vehicle_model.h"

#include "vehicle/gear_coupling.h"

#include <stdexcept>

namespace ridersim::vehicle {

namespace {

/// Pin joints turn about their frames' z axis. Turning both frames half a turn about y makes the joint
/// angle a rotation about the chassis' -z, i.e. positive for forward rolling, with the body frame
/// parallel to the chassis at angle 0.
SimTK::Transform forwardRollingFrame(const SimTK::Vec3& origin) {
  return SimTK::Transform(SimTK::Rotation(SimTK::Pi, SimTK::YAxis), origin);
}

/// The wheel's spoke decoration: its reach from the axle and its half width, as fractions of the
/// wheel radius, and how far it stands out of the tyre's faces [m] (enough to win the depth test).
constexpr double kSpokeReach = 0.85;
constexpr double kSpokeHalfWidth = 0.07;
constexpr double kSpokeStandOut = 0.003;

/// An axisymmetric disc spinning about its z axis with `spin` [kg·m²] about it, `diameter` about x, y.
SimTK::Inertia discInertia(double spin, double diameter) {
  return SimTK::Inertia(SimTK::Vec3(diameter, diameter, spin));
}

/// The chassis less its rotors when they are bodies of their own: they sit on the chassis' COM, so
/// only their masses and central inertias come off. `axleInertia` [kg·m²] is added about the axle
/// direction (z): the reduced drivetrain's share (ReducedDrivetrain).
SimTK::Body::Rigid chassisBody(const ChassisMassProperties& c, const SimTK::MassProperties& rotors,
                               double axleInertia) {
  const SimTK::Vec3 com(0, c.comAboveAxle, 0);
  const SimTK::Vec3 moments(c.rollInertia, c.yawInertia, c.pitchInertia + axleInertia);
  if (!(moments[2] > 0 && moments[2] <= moments[0] + moments[1]))
    throw std::invalid_argument("the chassis' inertia with its wheels' reduced drivetrain is not a rigid body's "
                                "(pitch inertia " + std::to_string(moments[2]) + " kg·m²)");
  const SimTK::Inertia aboutCom = SimTK::Inertia(moments) - rotors.calcCentralInertia();
  const double mass = c.mass - rotors.getMass();
  return SimTK::Body::Rigid(SimTK::MassProperties(mass, com, aboutCom.shiftFromMassCenter(com, mass)));
}

/// One rotor: a disc spinning about z with the rotor's inertia and mass, centred on its body origin.
SimTK::MassProperties rotorMassProperties(const MotorSpec& motor) {
  return SimTK::MassProperties(motor.rotorMass, SimTK::Vec3(0),
                               discInertia(motor.rotorInertia, motor.rotorInertia / 2));
}

/// The spoke of a reduced-drivetrain wheel, drawn on the chassis at the true wheel angle: the wheel
/// body turns s times as far (ReducedDrivetrain), so a spoke fixed on it would show the wheel spinning
/// s times too fast.
class TrueAngleSpoke : public SimTK::DecorationGenerator {
 public:
  TrueAngleSpoke(const SimTK::MobilizedBody& wheel, const SimTK::MobilizedBody& chassis, double spinScale,
                 const SimTK::Transform& X_CF, const SimTK::Transform& X_WS, const SimTK::DecorativeGeometry& spoke)
      : wheel_(wheel), chassis_(chassis), spinScale_(spinScale), X_CF_(X_CF), X_WS_(X_WS), spoke_(spoke) {}

  void generateDecorations(const SimTK::State& state, SimTK::Array_<SimTK::DecorativeGeometry>& out) override {
    const double angle = wheel_.getOneQ(state, SimTK::MobilizerQIndex(0)) / spinScale_;
    const SimTK::Transform X_CW = X_CF_ * SimTK::Transform(SimTK::Rotation(angle, SimTK::ZAxis)) *
                                  ~forwardRollingFrame(SimTK::Vec3(0));
    SimTK::DecorativeGeometry g = spoke_;
    g.setBodyId(chassis_.getMobilizedBodyIndex());
    g.setTransform(X_CW * X_WS_);
    out.push_back(g);
  }

 private:
  SimTK::MobilizedBody wheel_, chassis_;
  double spinScale_;
  SimTK::Transform X_CF_, X_WS_;
  SimTK::DecorativeGeometry spoke_;
};

}  // namespace

ReducedDrivetrain ReducedDrivetrain::of(double wheelSpin, double rotorSpin, double gearRatio) {
  const double n = gearRatio, cross = wheelSpin + n * rotorSpin, reflected = wheelSpin + n * n * rotorSpin;
  ReducedDrivetrain d;
  d.spinScale = reflected / cross;
  d.spinInertia = cross * cross / reflected;
  d.chassisInertia = wheelSpin - d.spinInertia;  // J_c less the rotor's own J_r, which the chassis holds
  return d;
}

VehicleModel::VehicleModel(const VehicleSpec& spec, SimTK::SimbodyMatterSubsystem& matter,
                           SimTK::GeneralForceSubsystem& forces, const VehicleModelOptions& options)
    : spec_(spec), chassisMass_(deriveChassisMassProperties(spec)) {
  const bool rotors = options.rotorBodies && spec.motor.rotorInertia > 0;
  hasRotors_ = rotors && options.gear != GearConstraint::ReducedInertia;
  if (rotors && !hasRotors_)
    reduced_ = ReducedDrivetrain::of(spec.wheel.spinInertia, spec.motor.rotorInertia, gearRatio());
  else
    reduced_.spinInertia = spec.wheel.spinInertia;
  const SimTK::MassProperties rotor = rotorMassProperties(spec.motor);
  const SimTK::MassProperties bothRotors =
      hasRotors_ ? SimTK::MassProperties(2 * rotor.getMass(), SimTK::Vec3(0), 2 * rotor.getInertia())
                 : SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0));
  chassis_ = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(),
                                        chassisBody(chassisMass_, bothRotors, 2 * reduced_.chassisInertia),
                                        SimTK::Transform());
  addWheelsAndDrivetrain(matter, options);

  const TireSpec& tireSpec =
      options.tireOverride ? *options.tireOverride
                           : (options.tireSet.empty() ? spec.defaultTire() : spec.tireSet(options.tireSet));
  const TireLaw law(tireSpec, spec.wheel.radius, options.tireSwitches);
  ground_ = options.ground ? options.ground : std::make_shared<const ground::GroundProfile>();
  for (Side side : kBothSides)
    tires_[sideIndex(side)] = TireForce(forces, wheel(side), law, 1.0 / reduced_.spinScale, options.ground);

  const double n = gearRatio();
  SimTK::MobilizedBody shafts[2];
  double ratios[2];
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    shafts[k] = hasRotors_ ? SimTK::MobilizedBody(rotors_[k]) : SimTK::MobilizedBody(wheels_[k]);
    ratios[k] = hasRotors_ ? 1.0 : n / reduced_.spinScale;
  }
  motors_ = MotorTorques(forces, spec.motor, MotorShaft{shafts[0], ratios[0]},
                         MotorShaft{shafts[1], ratios[1]});
  sensors_.emplace(chassis_, shafts, ratios, n, spec.sensors.encoderCountsPerRev);
  addDecorations();
}

void VehicleModel::addWheelsAndDrivetrain(SimTK::SimbodyMatterSubsystem& matter,
                                          const VehicleModelOptions& options) {
  const WheelSpec& w = spec_.wheel;
  const SimTK::Body::Rigid wheelBody(
      SimTK::MassProperties(w.mass, SimTK::Vec3(0), discInertia(reduced_.spinInertia, w.diameterInertia)));
  const SimTK::Body::Rigid rotorBody(rotorMassProperties(spec_.motor));
  const SimTK::Vec3 chassisCom(0, chassisMass_.comAboveAxle, 0);

  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    const SimTK::Vec3 hub(0, 0, lateralSign(side) * spec_.geometry.trackWidth / 2);
    wheels_[k] = SimTK::MobilizedBody::Pin(chassis_, forwardRollingFrame(hub), wheelBody,
                                           forwardRollingFrame(SimTK::Vec3(0)));
    if (!hasRotors_) continue;
    rotors_[k] = SimTK::MobilizedBody::Pin(chassis_, forwardRollingFrame(chassisCom), rotorBody,
                                           forwardRollingFrame(SimTK::Vec3(0)));
    // f(q_rotor, q_wheel) = q_rotor - N·q_wheel (Function::Linear: coefficients, then the constant).
    SimTK::Vector c(3);
    c[0] = 1;
    c[1] = -gearRatio();
    c[2] = 0;
    const std::vector<SimTK::MobilizedBodyIndex> bodies{rotors_[k].getMobilizedBodyIndex(),
                                                        wheels_[k].getMobilizedBodyIndex()};
    if (options.gear == GearConstraint::Nonholonomic)
      gears_[k] = GearCoupling(matter, rotors_[k], wheels_[k], gearRatio());
    else if (options.gear == GearConstraint::CoordinateCoupler)
      gears_[k] = SimTK::Constraint::CoordinateCoupler(
          matter, new SimTK::Function::Linear(c), bodies,
          std::vector<SimTK::MobilizerQIndex>{SimTK::MobilizerQIndex(0), SimTK::MobilizerQIndex(0)});
    else
      gears_[k] = SimTK::Constraint::SpeedCoupler(
          matter, new SimTK::Function::Linear(c), bodies,
          std::vector<SimTK::MobilizerUIndex>{SimTK::MobilizerUIndex(0), SimTK::MobilizerUIndex(0)});
  }
}

const SimTK::MobilizedBody::Pin& VehicleModel::rotor(Side side) const {
  if (!hasRotors_) throw std::logic_error("this vehicle model has massless rotors and no rotor bodies");
  return rotors_[sideIndex(side)];
}

SimTK::Transform VehicleModel::platformStance() const {
  return SimTK::Transform(SimTK::Vec3(0, spec_.geometry.platformTopAboveAxle, 0));
}

SimTK::Vec3 VehicleModel::gripStation(Side side) const {
  const VehicleGeometry& g = spec_.geometry;
  return SimTK::Vec3(g.gripForward, g.gripAboveAxle, lateralSign(side) * g.gripHalfSpacing);
}

SimTK::Vec3 VehicleModel::imuStation() const {
  // On the column, the straight line from the platform's centre to the grips' centre.
  const VehicleGeometry& g = spec_.geometry;
  const double along = (g.imuAboveAxle - g.platformTopAboveAxle) / (g.gripAboveAxle - g.platformTopAboveAxle);
  return SimTK::Vec3(along * g.gripForward, g.imuAboveAxle, 0);
}

void VehicleModel::addDecorations() {
  const VehicleGeometry& g = spec_.geometry;
  SimTK::Body& body = chassis_.updBody();
  const double platformCentre = g.platformTopAboveAxle - g.platformThickness / 2;
  body.addDecoration(SimTK::Transform(SimTK::Vec3(0, platformCentre, 0)),
                     SimTK::DecorativeBrick(SimTK::Vec3(g.platformLength, g.platformThickness,
                                                        g.platformWidth) / 2)
                         .setColor(SimTK::Gray));
  const double baseCentre = g.platformTopAboveAxle - g.platformThickness - g.baseHeight / 2;
  body.addDecoration(SimTK::Transform(SimTK::Vec3(0, baseCentre, 0)),
                     SimTK::DecorativeBrick(SimTK::Vec3(g.baseLength, g.baseHeight, g.baseWidth) / 2)
                         .setColor(SimTK::Blue));
  // Handlebar column from the platform to the grips, and the bar between the grips.
  const SimTK::Vec3 bottom(0, g.platformTopAboveAxle, 0), top(g.gripForward, g.gripAboveAxle, 0);
  body.addDecoration(SimTK::Transform(),
                     SimTK::DecorativeLine(bottom, top).setLineThickness(4).setColor(SimTK::Black));
  body.addDecoration(SimTK::Transform(),
                     SimTK::DecorativeLine(gripStation(Side::Left), gripStation(Side::Right))
                         .setLineThickness(4)
                         .setColor(SimTK::Black));
  const double radius = spec_.wheel.radius, halfWidth = spec_.wheel.width / 2;
  for (Side side : kBothSides) {
    SimTK::Body& wheel = wheels_[sideIndex(side)].updBody();
    // DecorativeCylinder runs along its y axis; the wheel spins about z.
    wheel.addDecoration(SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis)),
                        SimTK::DecorativeCylinder(radius, halfWidth).setColor(SimTK::Black));
    // One white spoke from the hub towards the rim (along the wheel's +y, up at q = 0), standing a
    // little out of both faces of the tyre: a plain disc looks the same at every angle, the spoke
    // shows the wheel's rotation in pictures.
    const double spokeHalfLength = kSpokeReach * radius / 2;
    const SimTK::Transform X_WS(SimTK::Vec3(0, spokeHalfLength, 0));
    const SimTK::DecorativeBrick spoke(SimTK::Vec3(kSpokeHalfWidth * radius, spokeHalfLength, halfWidth + kSpokeStandOut));
    SimTK::DecorativeGeometry white = spoke;
    white.setColor(SimTK::White);
    if (reduced_.spinScale == 1) {
      wheel.addDecoration(X_WS, white);
      continue;
    }
    auto& system = SimTK::MultibodySystem::updDowncast(chassis_.updMatterSubsystem().updSystem());
    if (!system.hasDecorationSubsystem()) SimTK::DecorationSubsystem decorations(system);
    const SimTK::Vec3 hub(0, 0, lateralSign(side) * g.trackWidth / 2);
    system.updDecorationSubsystem().addDecorationGenerator(
        SimTK::Stage::Position, new TrueAngleSpoke(wheels_[sideIndex(side)], chassis_, reduced_.spinScale,
                                                   forwardRollingFrame(hub), X_WS, white));
  }
}

}  // namespace ridersim::vehicle
