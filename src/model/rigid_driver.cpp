#include "model/rigid_driver.h"

#include "driver/driver_decoration.h"
#include "driver/reference_pose.h"
#include "model/segmented_driver.h"

namespace ridersim::model {

SimTK::MobilizedBody addRigidDriver(Rig& rig, const anthropometry::SegmentSet& segments,
                                    const driver::DriverPosture& posture) {
  const driver::DriverAttachment at = vehicleAttachment(rig, segments, posture);
  const driver::ReferencePose pose =
      driver::solveReferencePose(segments, posture, {~at.X_PS * at.grips[0], ~at.X_PS * at.grips[1]});
  // Sum the segments' mass properties about the chassis origin, in the chassis frame.
  double mass = 0;
  SimTK::Vec3 firstMoment(0);
  SimTK::Inertia aboutOrigin(0);
  for (std::size_t i = 0; i < segments.segments.size(); ++i) {
    const anthropometry::Segment& seg = segments.segments[i];
    const SimTK::Transform X_CB = at.X_PS * pose.X_SB[i];
    const SimTK::Vec3 com = X_CB * seg.com;
    const SimTK::Inertia central = SimTK::Inertia(seg.inertia).reexpress(~X_CB.R());
    mass += seg.mass;
    firstMoment += seg.mass * com;
    aboutOrigin += central.shiftFromMassCenter(-com, seg.mass);
  }
  SimTK::Body::Rigid body(SimTK::MassProperties(mass, firstMoment / mass, SimTK::UnitInertia(aboutOrigin / mass)));
  for (std::size_t i = 0; i < segments.segments.size(); ++i) {
    SimTK::Transform X_BD;
    SimTK::DecorativeEllipsoid look = driver::segmentDecoration(segments.segments[i], X_BD);
    body.addDecoration(at.X_PS * pose.X_SB[i] * X_BD, look);
  }
  return SimTK::MobilizedBody::Weld(rig.updVehicle().updChassis(), SimTK::Transform(), body, SimTK::Transform());
}

RigidDriver::RigidDriver(SimTK::MobilizedBody body) : body_(body) {}

double RigidDriver::mass() const { return body_.getDefaultMassProperties().getMass(); }

SimTK::Vec3 RigidDriver::centerOfMass(const SimTK::State& state) const {
  return body_.findMassCenterLocationInGround(state);
}

ContactForces RigidDriver::contactForces(const SimTK::State& state) const {
  // The weld pushes on the driver with F; the driver pushes on the chassis with -F.
  const SimTK::Vec3 onDriver = body_.findMobilizerReactionOnBodyAtMInGround(state)[1];
  ContactForces f;
  f.feet[0] = f.feet[1] = -0.5 * onDriver;
  // The lump stands on the platform as one body: each cell weighs half of it, normal to the
  // platform (the lump's frame is parallel to the chassis). It has no soles: no centre of pressure.
  const SimTK::Vec3 inPlatform = ~body_.getBodyRotation(state) * f.feet[0];
  for (interface::LoadCellReading& c : f.cells) {
    c.normal = -inPlatform[1];
    c.shear = SimTK::Vec3(inPlatform[0], 0, inPlatform[2]);
  }
  return f;
}

}  // namespace ridersim::model
