#pragma once
// The driver as Simbody bodies and joints, standing on a platform body and holding a handlebar
// body given by the caller (a fixed stand in tests, the chassis on the vehicle).
//
// Topology (kept small for speed: 3 constraint equations):
//  - the left foot is welded to the platform and roots the driver's tree; the left ankle, knee and
//    hip are Reverse mobilizers (built outboard to inboard) so that their q keep the anatomical
//    meaning; the pelvis follows, then the torso (lumbar ball), neck and head (balls), the right
//    leg (hip and knee pins) and the arms (shoulder balls, elbow pins, wrist balls);
//  - the right foot is its own Weld mobilizer on the platform; its leg loop is closed at the right
//    ankle by a PointOnLine constraint between calf and foot along the foot's lateral axis (2
//    equations: a Ball's third, along the ankle-to-ankle line, would repeat what the rigid
//    pelvis-and-pins linkage already fixes);
//  - with releasable feet (DriverAttachment::releasableFeet, a rider who steps off) each foot is a
//    locked Free mobilizer instead of a Weld, and once the right foot has left, its loop is open and
//    a Ball (disabled until then) takes over from the PointOnLine at the ankle;
//  - both ankles' dorsiflexion follows a schedule (driver/ankle_lock.h: 1 equation on their mean,
//    as the leg loop ties one ankle to the other; it shares the ankle moment equally): the synergy that keeps
//    the COM over the feet as the knees and hips bend (reference_pose.h, ankleSynergy), plus the
//    driver's lean about the ankles (motion/motion_profile.h, ankleLean). The
//    ankles are braced, as riders stand: this ties the light chassis (0.3 kg·m² in pitch with the
//    rotors) to the legs, as the balance controller's 1 kHz pitch-rate loop needs; on springs at
//    the ankles the chassis would have a pitch mode of its own far above that loop's sampling rate;
//  - the hands are free bodies on the wrists, held on the grips by a compliant coupling
//    (interface/grip_coupling.h): the share of weight and of inertial load the hands carry is set
//    by that coupling and the postural control, not by a loop closure.
// The welded feet are watched: what each exerts on the platform is read as load cells read it
// (interface/load_cells.h), so a foot that would pull, tip or slide is reported.
// Every body frame is its segment frame (anthropometry/segment.h), and every joint's frames are
// placed so that q = 0 is the reference pose (reference_pose.h): the model is assembled at q = 0.
// Knee, hip and elbow are Pin joints about the segments' lateral axis with q = flexion - reference
// flexion (flexion positive); Motions attached to them prescribe the driver's movements. The
// other joints are balls under postural control (passive_joints.h).
// Frontal-plane hips (the hips' channel of driver/active_balance.h on): each hip is two Pins in
// series through a massless body, ab/adduction about the thigh's forward axis (free, under a
// passive spring-damper and the feedback) then flexion (prescribed as above), so the legs, the
// pelvis and the platform form a four-bar in the frontal plane and the body can stay upright while
// the platform rolls; the right ankle's loop is then closed by a Ball (3 equations: the ankles'
// spacing is no longer fixed by the pins).

#include <array>
#include <memory>
#include <vector>

#include "anthropometry/segment_set.h"
#include "core/mobilizer_reactions.h"
#include "core/simbody.h"
#include "driver/active_balance.h"
#include "driver/ankle_lock.h"
#include "driver/driver_posture.h"
#include "driver/joint.h"
#include "driver/passive_joints.h"
#include "driver/reference_pose.h"
#include "interface/grip_coupling.h"

namespace ridersim::driver {

/// Where the driver stands and what it holds.
struct DriverAttachment {
  SimTK::MobilizedBodyIndex platform;  ///< body the feet stand on
  /// Stance frame in the platform frame: origin on the standing surface midway between the sole
  /// centres, x forward, y up (surface normal), z to the driver's right.
  SimTK::Transform X_PS;
  SimTK::MobilizedBodyIndex handlebar;  ///< body the hands hold (may be the platform)
  std::array<SimTK::Vec3, 2> grips{{SimTK::Vec3(0), SimTK::Vec3(0)}};  ///< left, right, handlebar frame
  /// Handlebar frame in the platform frame in the reference configuration (identity when they are
  /// one body).
  SimTK::Transform X_PH;
  /// Feet that can leave (a rider who steps off, step_off.h): each foot is then a Free mobilizer on
  /// the platform, locked at its standing pose (q = 0) until releaseFoot() unlocks it. A locked
  /// mobilizer is prescribed, not a constraint: the same 3 equations, and its reaction (the load
  /// cells' reading) is read as a weld's. Free mobilizers transmit nothing, so an unlocked foot's
  /// driver moves as if its tree hung from Ground. False: the feet are Weld mobilizers.
  bool releasableFeet = false;
};

/// A joint driven by a Motion: its mobilizer, reference angle and sign convention.
struct ActuatedJoint {
  JointId joint;
  SimTK::MobilizedBodyIndex mobilizer;  ///< the Pin mobilizer (for Motions, findMotionForces)
  double referenceAngle = 0;            ///< flexion in the reference pose [rad]
  bool reversed = false;                ///< built outboard to inboard (left leg): q means the same
  /// Flexion angle = referenceAngle + q, in both directions; a positive mobility force flexes.
};

/// Force and moment at a point, in Ground: moment about `point` [N·m], force [N].
struct PointLoad {
  SimTK::Vec3 point{0};
  SimTK::SpatialVec load{SimTK::Vec3(0), SimTK::Vec3(0)};
};

/// The load the anatomically proximal segment exerts on the distal one at the joint centre.
struct JointLoad {
  JointId joint;
  SimTK::Vec3 centre{0};              ///< joint centre in Ground [m]
  SimTK::SpatialVec inGround;          ///< moment about the centre, force; Ground axes
  SimTK::SpatialVec inDistal;          ///< the same in the distal segment's frame axes
  SimTK::Vec3 passiveTorque{0};        ///< part of the moment from the passive torque, Ground
};

class DriverModel {
 public:
  const SimTK::SimbodyMatterSubsystem& matter() const { return *matter_; }
  const anthropometry::SegmentSet& segments() const { return segments_; }
  const ReferencePose& referencePose() const { return pose_; }
  const DriverAttachment& attachment() const { return attachment_; }

  /// The body of a segment.
  SimTK::MobilizedBodyIndex body(SegmentKind kind, std::optional<Side> side = kMidline) const;
  const std::vector<ActuatedJoint>& actuatedJoints() const { return actuated_; }
  const ActuatedJoint& actuated(JointKind kind, Side side) const;
  /// Flexion of an actuated joint [rad] (Stage::Position).
  double flexion(const SimTK::State& state, JointKind kind, Side side) const;
  /// Sagittal flexion of a shoulder ball [rad] (Stage::Position): the angle from the torso's
  /// downward long axis (-y) to the upper arm's shoulder-to-elbow axis (-y of the arm) projected on
  /// the torso's x-y plane, positive toward the torso's +x (arm forward). From the ball's rotation
  /// with its reference-pose offset, so it is the anatomical angle (not 0 at q = 0). joint_angles.cpp.
  double shoulderFlexion(const SimTK::State& state, Side side) const;

  /// Number of constraint equations the driver adds (its loop closures and the ankle lock), at a
  /// state realized to Instance.
  int numConstraintEquations(const SimTK::State& state) const;

  double totalMass() const;
  /// Whole-body centre of mass in Ground [m] (Stage::Position).
  SimTK::Vec3 wholeBodyCom(const SimTK::State& state) const;
  /// The whole-body centre of mass [m] and its velocity [m/s], in Ground.
  struct ComMotion {
    SimTK::Vec3 location, velocity;
  };
  /// Both in one pass over the segments (Stage::Velocity).
  ComMotion wholeBodyComMotion(const SimTK::State& state) const;

  /// Load the driver exerts ON the platform through each foot (left, right), at the sole centre
  /// (Stage::Acceleration).
  std::array<PointLoad, 2> footForces(const SimTK::State& state) const;
  /// Load the driver exerts ON the handlebar through each hand, at the hand's grip point
  /// (Stage::Velocity).
  std::array<PointLoad, 2> handForces(const SimTK::State& state) const;
  /// Every joint of allJoints(), in that order (Stage::Acceleration).
  std::vector<JointLoad> jointLoads(const SimTK::State& state) const;
  /// Torque an actuated joint needs to follow its Motion, flexing positive [N·m]
  /// (Stage::Acceleration; 0 for a joint without a Motion).
  double actuatedTorque(const SimTK::State& state, JointKind kind, Side side) const;

  /// Sets the passive joints' postural torques so that, with the actuated joints held and the
  /// supports at rest, `state`'s pose (normally the reference pose, u = 0) is a static equilibrium:
  /// the smallest torques (least squares) that, together with the loop reactions, balance the
  /// applied forces on every unactuated driver mobility. Needs Stage::Position; returns the
  /// largest residual generalized force [N·m] (0 up to round-off when the balance is possible).
  double balanceReferencePosture(SimTK::State& state) const;

  /// Makes `state` (the reference pose at rest, Stage::Position) the driver's standing start: the
  /// grips preloaded so that both hands together exert `handsOnBar` [N, handlebar axes] on the
  /// handlebar, and the postural torques solved for that. Returns balanceReferencePosture's residual.
  double prepareStanding(SimTK::State& state, const SimTK::Vec3& handsOnBar) const;

  const PassiveJointTorques& passiveJoints() const { return *passive_; }
  /// The postural feedback's torques (driver/active_balance.h); null for a passive rider.
  const PosturalFeedbackTorques* feedback() const { return feedback_; }
  /// Its gains and delays, for this subject; empty for a passive rider.
  const std::optional<ActiveBalanceSpec>& activeBalance() const { return active_; }
  /// The fastest decay rate [1/s] of a joint damper on the segment it turns: damping over the
  /// distal segment's inertia about the joint, per axis, the grips' torsional damping added at the
  /// wrists (the feet, welded, are left out; releasable feet are in). An explicit step must resolve it.
  double fastestJointDampingRate() const;
  const interface::GripCoupling& grips() const { return *grip_; }
  const PosturalControlSpec& posturalControl() const { return postural_; }

  /// Lets foot `side` leave the platform for the rest of the run (an Instance-stage change); only
  /// with DriverAttachment::releasableFeet. footForces() reads zero for it from then on.
  void releaseFoot(SimTK::State& state, Side side) const;
  bool footReleased(const SimTK::State& state, Side side) const;


  /// How one anatomical joint is realised in the multibody system.
  struct JointRealisation {
    enum class Kind { Mobilizer, ReverseMobilizer, Constraint } kind = Kind::Mobilizer;
    JointId joint;
    int proximal = -1, distal = -1;          ///< segment indices
    SimTK::MobilizedBodyIndex mobilizer;     ///< the body whose mobilizer this joint is
    SimTK::ConstraintIndex constraint;       ///< Kind::Constraint: the loop closure
    /// Kind::Constraint with releasable feet: the Ball that replaces the closure once the foot has
    /// left the platform (a PointOnLine would let the foot slide off along its line).
    SimTK::ConstraintIndex afterRelease;
    SimTK::ConstraintIndex lock;             ///< the ankles: the constraint holding dorsiflexion
    /// Frontal-plane hips (driver.active_balance.hips): the Pin that turns the thigh in ab/adduction,
    /// in series with the flexion Pin (`mobilizer`) through a massless body; invalid otherwise.
    SimTK::MobilizedBodyIndex abduction;
    /// That massless body, whose origin is the hip's centre (the child of whichever Pin is built first
    /// from the tree's root side); invalid otherwise.
    SimTK::MobilizedBodyIndex frame;
    int passive = -1;                        ///< index in PassiveJointTorques, -1 if actuated
    int feedback = -1;                       ///< index in PosturalFeedbackTorques, -1 if none
  };
  const std::vector<JointRealisation>& jointRealisations() const { return joints_; }

 private:
  friend DriverModel buildDriver(SimTK::SimbodyMatterSubsystem&, SimTK::GeneralForceSubsystem&,
                                 const anthropometry::SegmentSet&, const DriverPosture&,
                                 const PassiveJointParameters&, const interface::GripSpec&,
                                 const DriverAttachment&, const DorsiflexionSchedule&);
  DriverModel(const SimTK::SimbodyMatterSubsystem& matter, anthropometry::SegmentSet segments)
      : matter_(&matter), segments_(std::move(segments)) {}

  /// What constraint `ix` exerts on segment `distal`, moment about `centre` (Stage::Acceleration).
  SimTK::SpatialVec constraintLoadOnDistal(const SimTK::State& state, SimTK::ConstraintIndex ix, int distal,
                                           const SimTK::Vec3& centre) const;
  SimTK::SpatialVec loadOnDistalAtCentre(const SimTK::State& state, const JointRealisation& j,
                                         const SimTK::Vector_<SimTK::SpatialVec>& reactions,
                                         const SimTK::Vec3& centre) const;
  /// The loads the welded segments of `kind` (feet or hands) exert on their support, at `landmark`.
  std::array<PointLoad, 2> supportLoads(const SimTK::State& state, SegmentKind kind,
                                        const std::string& landmark) const;

  const SimTK::SimbodyMatterSubsystem* matter_;
  anthropometry::SegmentSet segments_;
  ReferencePose pose_;
  DriverAttachment attachment_;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;  ///< indexed like segments_.segments
  std::vector<ActuatedJoint> actuated_;
  std::vector<JointRealisation> joints_;           ///< in allJoints() order
  const PassiveJointTorques* passive_ = nullptr;   ///< owned by the force subsystem
  const interface::GripCoupling* grip_ = nullptr;  ///< owned by the force subsystem
  const PosturalFeedbackTorques* feedback_ = nullptr;  ///< owned by the force subsystem; may be null
  /// The mobilizers' reactions, once per realized sample for the feet's and the joints' loads.
  MobilizerReactions reactions_;
  std::optional<ActiveBalanceSpec> active_;
  PosturalControlSpec postural_;
};

/// Adds the driver to `matter` and `forces`: bodies, joints, the leg loop constraint, postural
/// joint torques, the hands' grip coupling and decorative geometry.
/// The ankles' dorsiflexion follows `ankles` beyond the reference (empty: held at the reference).
/// Throws InputError if the grips are out of reach.
DriverModel buildDriver(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                        const anthropometry::SegmentSet& segments, const DriverPosture& posture,
                        const PassiveJointParameters& passive, const interface::GripSpec& grip,
                        const DriverAttachment& attachment,
                        const DorsiflexionSchedule& ankles = {});

}  // namespace ridersim::driver
