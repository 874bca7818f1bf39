#pragma once
// The driver as one rigid body welded to the chassis (the paper's category A: "the driver as a rigid
// body fixed to the chassis"). Its load on the vehicle is the weld's reaction, reported as the
// platform force (split equally between the feet, since a rigid lump has no separate feet); the
// hands carry nothing.

#include "anthropometry/segment_set.h"
#include "driver/driver_posture.h"
#include "model/attached_driver.h"
#include "model/rig.h"

namespace ridersim::model {

/// Welds the driver's segments, in the reference pose on this vehicle (as the segmented driver would
/// stand), to the chassis as one body with their summed mass properties and their decorations.
SimTK::MobilizedBody addRigidDriver(Rig& rig, const anthropometry::SegmentSet& segments,
                                    const driver::DriverPosture& posture);

class RigidDriver final : public AttachedDriver {
 public:
  /// `body` is welded to the chassis: the Rig's lumped driver or addRigidDriver()'s.
  explicit RigidDriver(SimTK::MobilizedBody body);

  DriverKind kind() const override { return DriverKind::Rigid; }
  double mass() const override;
  SimTK::Vec3 centerOfMass(const SimTK::State& state) const override;
  ContactForces contactForces(const SimTK::State& state) const override;
  std::vector<JointLoad> jointLoads(const SimTK::State&) const override { return {}; }
  std::vector<ActuatedJointState> actuatedJoints(const SimTK::State&) const override { return {}; }
  std::vector<JointAngle> jointAngles(const SimTK::State&) const override { return {}; }
  std::vector<NamedBody> bodies() const override { return {{body_.getMobilizedBodyIndex(), "driver"}}; }

 private:
  SimTK::MobilizedBody body_;
};

}  // namespace ridersim::model
