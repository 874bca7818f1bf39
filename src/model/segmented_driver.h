#pragma once
// The 16-segment driver (driver/driver_model.h) standing on the vehicle: feet on the chassis
// platform, hands on the handlebar grips, the whole-body COM over the axle, and the elbow, hip and
// knee following a MotionProfile through Simbody Motions.

#include <memory>

#include "anthropometry/segment_set.h"
#include "driver/dismount_support.h"
#include "driver/driver_model.h"
#include "driver/step_off_spec.h"
#include "interface/interface_spec.h"
#include "model/attached_driver.h"
#include "model/rig.h"
#include "motion/motion_profile.h"

namespace ridersim::model {

/// Where the driver's feet and hands go on this vehicle (chassis frame), with the stance placed so
/// that the driver's reference-pose COM is over the axle.
driver::DriverAttachment vehicleAttachment(const Rig& rig, const anthropometry::SegmentSet& segments,
                                           const driver::DriverPosture& posture);

/// `posture` with its ankle dorsiflexion solved so that the driver stands with its COM over its
/// feet on this vehicle (driver::balanceOverFeet), if the posture asks for it.
driver::DriverPosture balancedPosture(const Rig& rig, const anthropometry::SegmentSet& segments,
                                      const driver::DriverPosture& posture);

class SegmentedDriver final : public AttachedDriver {
 public:
  /// Adds the driver to `rig` (before its topology is realized) and prescribes its actuated joints.
  /// With `stepOff` the feet are releasable and the rider leaves at its times (driver/step_off.h).
  SegmentedDriver(Rig& rig, const anthropometry::SegmentSet& segments, const driver::DriverPosture& posture,
                  const driver::PassiveJointParameters& passive, const interface::DriverInterfaceSpec& interface,
                  const motion::MotionProfile& motion, const std::optional<driver::StepOffSpec>& stepOff = std::nullopt);

  /// Preloads the grips to the set hand share and solves the postural torques, so that the start
  /// is a static equilibrium with the hands carrying what the interface spec says.
  void prepareInitialState(SimTK::State& state) const override;
  FootSupport footSupport() const override { return support_; }
  double fastestDampingRate() const override;
  void addEventHandlers(SimTK::MultibodySystem& system, double period,
                        std::function<void(double, int, double)> onGripRelease) const override;
  void addStepOff(SimTK::MultibodySystem& system, std::function<void(double, const std::string&)> onLeave) const override;
  bool footOnPlatform(const SimTK::State& state, Side side) const override { return !model_->footReleased(state, side); }

  std::vector<NamedBody> bodies() const override;
  const driver::DriverModel& model() const { return *model_; }

  DriverKind kind() const override { return DriverKind::Segmented; }
  double mass() const override { return model_->totalMass(); }
  SimTK::Vec3 centerOfMass(const SimTK::State& state) const override { return model_->wholeBodyCom(state); }
  ContactForces contactForces(const SimTK::State& state) const override;
  std::vector<JointLoad> jointLoads(const SimTK::State& state) const override;
  std::vector<ActuatedJointState> actuatedJoints(const SimTK::State& state) const override;
  std::vector<JointAngle> jointAngles(const SimTK::State& state) const override;

 private:
  /// The stance frame in Ground (Stage::Position).
  SimTK::Transform stanceInGround(const SimTK::State& state) const;

  const Rig& rig_;
  std::unique_ptr<driver::DriverModel> model_;
  SimTK::Vec3 standingHands_{0};
  double gravity_ = 0;  ///< [m/s²] weighs the driver for its postural feedback
  FootSupport support_;
  std::optional<driver::StepOffSpec> stepOff_;
  const driver::DismountSupport* dismount_ = nullptr;  ///< owned by the force subsystem; with stepOff_
};

}  // namespace ridersim::model
