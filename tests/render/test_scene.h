#pragma once
// A small rider-on-a-two-wheeler scene for the renderer tests and bench: a chassis on a Free
// mobilizer, two wheels on pins (each with a bright spoke so that rotation shows) and a 12-body
// stick-figure driver welded to the chassis, each body with a distinct, known colour.
//
// Ground frame: x forward, y up, z to the driver's right. Lengths in metres.

#include "core/simbody.h"

namespace ridersim::test {

struct TestScene {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::MobilizedBody::Free chassis;
  SimTK::MobilizedBody::Pin rightWheel, leftWheel;
  SimTK::MobilizedBody::Weld head, torso;
  SimTK::State state;

  static constexpr double kWheelRadius = 0.22;   // [m]
  static constexpr double kTrackHalf = 0.30;     // wheel centre to the vehicle's mid-plane [m]
  static constexpr double kHeadHeight = 1.62;    // head centre above the axle [m]
  static constexpr double kHeadRadius = 0.11;    // [m]

  static SimTK::Vec3 headColor() { return {0.85, 0.15, 0.12}; }   // red
  static SimTK::Vec3 torsoColor() { return {0.15, 0.35, 0.80}; }  // blue
  static SimTK::Vec3 tireColor() { return {0.12, 0.12, 0.13}; }
  static SimTK::Vec3 spokeColor() { return {1.0, 0.75, 0.0}; }     // yellow
  static SimTK::Vec3 chassisColor() { return {0.20, 0.65, 0.30}; } // green

  TestScene() {
    using SimTK::Rotation;
    using SimTK::Transform;
    using SimTK::Vec3;
    matter.setShowDefaultGeometry(false);
    const SimTK::Body::Rigid rigid(SimTK::MassProperties(1, Vec3(0), SimTK::UnitInertia(1)));

    // Chassis: origin on the axle, platform just above it, a column up to a handlebar.
    SimTK::Body::Rigid chassisBody = rigid;
    chassisBody.addDecoration(Transform(Vec3(0, 0.06, 0)),
                              SimTK::DecorativeBrick(Vec3(0.24, 0.04, 0.22)).setColor(chassisColor()));
    chassisBody.addDecoration(Transform(Rotation(-0.25, SimTK::ZAxis), Vec3(0.22, 0.55, 0)),
                              SimTK::DecorativeCylinder(0.025, 0.46).setColor(Vec3(0.55, 0.56, 0.6)));
    chassisBody.addDecoration(Transform(Rotation(SimTK::Pi / 2, SimTK::XAxis), Vec3(0.34, 1.0, 0)),
                              SimTK::DecorativeCylinder(0.02, 0.28).setColor(Vec3(0.3, 0.3, 0.32)));
    chassis = SimTK::MobilizedBody::Free(matter.Ground(), Transform(), chassisBody, Transform());

    // Wheels: a tyre, a lighter hub and a spoke on the outer face, the axle along z.
    SimTK::Body::Rigid wheelBody = rigid;
    const Rotation axleAlongZ(SimTK::Pi / 2, SimTK::XAxis);
    wheelBody.addDecoration(Transform(axleAlongZ), SimTK::DecorativeCylinder(kWheelRadius, 0.045).setColor(tireColor()));
    wheelBody.addDecoration(Transform(axleAlongZ), SimTK::DecorativeCylinder(0.13, 0.05).setColor(Vec3(0.7, 0.7, 0.72)));
    for (double side : {-1.0, 1.0})
      wheelBody.addDecoration(Transform(Vec3(0, 0.1, side * 0.052)),
                              SimTK::DecorativeBrick(Vec3(0.02, 0.1, 0.004)).setColor(spokeColor()));
    rightWheel = SimTK::MobilizedBody::Pin(chassis, Transform(Vec3(0, 0, kTrackHalf)), wheelBody, Transform());
    leftWheel = SimTK::MobilizedBody::Pin(chassis, Transform(Vec3(0, 0, -kTrackHalf)), wheelBody, Transform());

    // Driver: ellipsoids welded to the chassis, standing on the platform.
    const Vec3 skin(0.93, 0.76, 0.62), trousers(0.25, 0.25, 0.3), shoes(0.1, 0.1, 0.1);
    head = addSegment(Vec3(-0.02, kHeadHeight, 0), SimTK::DecorativeSphere(kHeadRadius), headColor());
    torso = addSegment(Vec3(-0.04, 1.25, 0), SimTK::DecorativeEllipsoid(Vec3(0.11, 0.26, 0.17)), torsoColor());
    addSegment(Vec3(-0.03, 0.9, 0), SimTK::DecorativeEllipsoid(Vec3(0.11, 0.1, 0.16)), trousers);
    for (double side : {-1.0, 1.0}) {
      addSegment(Vec3(-0.02, 0.66, side * 0.09), SimTK::DecorativeEllipsoid(Vec3(0.07, 0.22, 0.07)), trousers);
      addSegment(Vec3(-0.02, 0.3, side * 0.09), SimTK::DecorativeEllipsoid(Vec3(0.055, 0.2, 0.055)), trousers);
      addSegment(Vec3(0.03, 0.12, side * 0.09), SimTK::DecorativeBrick(Vec3(0.12, 0.03, 0.045)), shoes);
      addSegment(Vec3(0.05, 1.28, side * 0.21), SimTK::DecorativeEllipsoid(Vec3(0.14, 0.05, 0.05)), torsoColor());
      addSegment(Vec3(0.24, 1.06, side * 0.21), SimTK::DecorativeEllipsoid(Vec3(0.12, 0.04, 0.04)), skin);
    }
    state = system.realizeTopology();
    chassis.setQToFitTranslation(state, Vec3(0, kWheelRadius, 0));
    system.realize(state, SimTK::Stage::Position);
  }

  /// Where the head centre is in Ground for the current state [m].
  SimTK::Vec3 headCentre() const { return head.getBodyOriginLocation(state); }
  SimTK::Vec3 rightWheelCentre() const { return rightWheel.getBodyOriginLocation(state); }

 private:
  SimTK::MobilizedBody::Weld addSegment(const SimTK::Vec3& where, const SimTK::DecorativeGeometry& shape,
                                        const SimTK::Vec3& color) {
    SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::DecorativeGeometry coloured = shape;
    coloured.setColor(color);
    body.addDecoration(SimTK::Transform(), coloured);
    return SimTK::MobilizedBody::Weld(chassis, SimTK::Transform(where), body, SimTK::Transform());
  }
};

}  // namespace ridersim::test
