#include "driver/driver_model.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "driver/ankle_lock.h"
#include "driver/driver_decoration.h"
#include "driver/reference_pose.h"

namespace ridersim::driver {

namespace {

using anthropometry::Segment;
using anthropometry::SegmentSet;
using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

SimTK::Body::Rigid makeBody(const Segment& s) {
  // MassProperties takes the inertia about the body origin (the proximal joint centre).
  const SimTK::Inertia aboutCom(s.inertia[0], s.inertia[1], s.inertia[2]);
  SimTK::Body::Rigid body(SimTK::MassProperties(s.mass, s.com, aboutCom.shiftFromMassCenter(s.com, s.mass)));
  Transform X_BD;
  const SimTK::DecorativeEllipsoid shape = segmentDecoration(s, X_BD);
  body.addDecoration(X_BD, shape);
  return body;
}

/// Joint frames F (in the proximal segment) and M (in the distal one), both at the joint centre and
/// coincident in the reference pose. For a pin, z of F and M is the axis; `flip` turns it to -z of
/// the segments, so that a positive q is flexion where flexion turns the distal segment clockwise
/// about the segments' z (the knee).
struct JointFrames {
  Transform X_PF, X_DM;
};

JointFrames jointFrames(const SegmentSet& set, const ReferencePose& pose, int proximal, int distal,
                        bool flip = false) {
  const Rotation R_PD = ~pose.X_SB[proximal].R() * pose.X_SB[distal].R();
  const Rotation A(flip ? SimTK::Pi : 0.0, SimTK::XAxis);
  return {Transform(R_PD * A, set.segments[distal].jointInParent), Transform(A, Vec3(0))};
}

/// Builds the bodies and joints in tree order and records how each anatomical joint is realised.
class Builder {
 public:
  Builder(SimTK::SimbodyMatterSubsystem& matter, const SegmentSet& set, const ReferencePose& pose)
      : matter_(matter), set_(set), pose_(pose), mobod_(set.segments.size()) {}

  int seg(SegmentKind kind, std::optional<Side> side = kMidline) const { return set_.indexOf(kind, side); }
  SimTK::MobilizedBodyIndex mobod(int segment) const { return mobod_[segment]; }

  /// A segment welded to a support body at its reference pose; `X_support_S` is the stance frame
  /// in the support's frame.
  /// `releasable`: a Free mobilizer locked by default at q = 0, the same pose (DriverAttachment).
  void weld(int segment, SimTK::MobilizedBodyIndex support, const Transform& X_support_S, bool releasable) {
    MobilizedBody& parent = matter_.updMobilizedBody(support);
    const Transform X_PF = X_support_S * pose_.X_SB[segment];
    if (releasable) {
      MobilizedBody::Free foot(parent, X_PF, makeBody(set_.segments[segment]), Transform());
      foot.lockByDefault(SimTK::Motion::Position);
      mobod_[segment] = foot.getMobilizedBodyIndex();
      return;
    }
    mobod_[segment] = MobilizedBody::Weld(parent, X_PF, makeBody(set_.segments[segment]), Transform())
                          .getMobilizedBodyIndex();
  }

  /// A ball or pin between proximal and distal; `reverse` builds it from the distal (already in
  /// the tree) to the proximal.
  template <class Joint>
  void joint(JointId id, int proximal, int distal, bool reverse, bool flip = false) {
    const JointFrames f = jointFrames(set_, pose_, proximal, distal, flip);
    DriverModel::JointRealisation r;
    r.joint = id;
    r.proximal = proximal;
    r.distal = distal;
    if (reverse) {
      MobilizedBody& parent = matter_.updMobilizedBody(mobod_[distal]);
      mobod_[proximal] = Joint(parent, f.X_DM, makeBody(set_.segments[proximal]), f.X_PF,
                               MobilizedBody::Reverse)
                             .getMobilizedBodyIndex();
      r.kind = DriverModel::JointRealisation::Kind::ReverseMobilizer;
      r.mobilizer = mobod_[proximal];
    } else {
      MobilizedBody& parent = matter_.updMobilizedBody(mobod_[proximal]);
      mobod_[distal] = Joint(parent, f.X_PF, makeBody(set_.segments[distal]), f.X_DM).getMobilizedBodyIndex();
      r.kind = DriverModel::JointRealisation::Kind::Mobilizer;
      r.mobilizer = mobod_[distal];
    }
    joints_.push_back(r);
  }

  /// The hip as two Pins in series through a massless body: ab/adduction about the F frame's x (the
  /// thigh's forward axis in the reference pose), then flexion about z as joint() builds it. The
  /// realisation's `mobilizer` is the flexion Pin's (for its Motion), `abduction` the other's.
  void frontalHip(JointId id, int pelvis, int thigh, bool reverse) {
    const JointFrames f = jointFrames(set_, pose_, pelvis, thigh);
    const Rotation zToX(SimTK::Pi / 2, SimTK::YAxis);  // a Pin turns about z; this frame's z is x
    const Transform X_PA(f.X_PF.R() * zToX, f.X_PF.p()), X_HA(zToX, Vec3(0));
    DriverModel::JointRealisation r;
    r.joint = id;
    r.proximal = pelvis;
    r.distal = thigh;
    if (reverse) {  // thigh -> flexion -> massless -> abduction -> pelvis
      MobilizedBody::Pin flexion(upd(thigh), f.X_DM, SimTK::Body::Massless(), Transform(), MobilizedBody::Reverse);
      MobilizedBody::Pin abduction(flexion, X_HA, makeBody(set_.segments[pelvis]), X_PA, MobilizedBody::Reverse);
      mobod_[pelvis] = abduction.getMobilizedBodyIndex();
      r.kind = DriverModel::JointRealisation::Kind::ReverseMobilizer;
      r.mobilizer = r.frame = flexion.getMobilizedBodyIndex();
      r.abduction = abduction.getMobilizedBodyIndex();
    } else {  // pelvis -> abduction -> massless -> flexion -> thigh
      MobilizedBody::Pin abduction(upd(pelvis), X_PA, SimTK::Body::Massless(), X_HA);
      MobilizedBody::Pin flexion(abduction, Transform(), makeBody(set_.segments[thigh]), f.X_DM);
      mobod_[thigh] = flexion.getMobilizedBodyIndex();
      r.kind = DriverModel::JointRealisation::Kind::Mobilizer;
      r.mobilizer = flexion.getMobilizedBodyIndex();
      r.abduction = r.frame = abduction.getMobilizedBodyIndex();
    }
    joints_.push_back(r);
  }

  /// A loop closed at a joint by `constraint`.
  void closure(JointId id, int proximal, int distal, SimTK::ConstraintIndex constraint) {
    DriverModel::JointRealisation r;
    r.kind = DriverModel::JointRealisation::Kind::Constraint;
    r.joint = id;
    r.proximal = proximal;
    r.distal = distal;
    r.constraint = constraint;
    joints_.push_back(r);
  }

  /// Marks the last joint built as an ankle whose dorsiflexion lockAnkles() will hold.
  void holdDorsiflexion() { lockedAnkles_.push_back(joints_.size() - 1); }

  /// Holds the marked ankles' dorsiflexion at the reference angle plus `schedule`, with one equation
  /// for all of them (driver/ankle_lock.h); inversion and axial rotation stay free.
  void lockAnkles(const DorsiflexionSchedule& schedule) {
    std::vector<LockedAnkle> ankles;
    for (std::size_t k : lockedAnkles_) {
      const int calf = joints_[k].proximal, foot = joints_[k].distal;
      const Rotation R_FC = ~pose_.X_SB[foot].R() * pose_.X_SB[calf].R();
      const double angle = std::acos(SimTK::clamp(-1.0, ~Vec3(1, 0, 0) * (R_FC * Vec3(0, 1, 0)), 1.0));
      ankles.push_back({&upd(foot), &upd(calf), angle});
    }
    const AnkleLock lock(ankles, schedule);
    for (std::size_t k : lockedAnkles_) joints_[k].lock = lock.getConstraintIndex();
  }

  MobilizedBody& upd(int segment) { return matter_.updMobilizedBody(mobod_[segment]); }
  std::vector<DriverModel::JointRealisation>& joints() { return joints_; }
  std::vector<SimTK::MobilizedBodyIndex>& bodies() { return mobod_; }

 private:
  SimTK::SimbodyMatterSubsystem& matter_;
  const SegmentSet& set_;
  const ReferencePose& pose_;
  std::vector<SimTK::MobilizedBodyIndex> mobod_;
  std::vector<DriverModel::JointRealisation> joints_;
  std::vector<std::size_t> lockedAnkles_;
};

/// The joints the postural feedback turns (driver/active_balance.h), each marked with its index
/// there: lumbar, neck and head, then the shoulders (left, right) and the ankles (left, right) if
/// their channels are on, then the hips (left, right) if theirs is.
std::vector<PosturalFeedbackTorques::Joint> feedbackJoints(Builder& b, const ActiveBalanceSpec& spec) {
  std::vector<PosturalFeedbackTorques::Joint> joints;
  const auto add = [&](JointId id) {
    for (DriverModel::JointRealisation& r : b.joints()) {
      if (!(r.joint == id)) continue;
      r.feedback = static_cast<int>(joints.size());
      joints.push_back({b.mobod(r.proximal), b.mobod(r.distal)});
    }
  };
  for (JointKind k : {JointKind::Lumbar, JointKind::Neck, JointKind::Head}) add({k, kMidline});
  if (spec.shouldersOn())
    for (Side side : {Side::Left, Side::Right}) add({JointKind::Shoulder, side});
  if (spec.anklesOn())
    for (Side side : {Side::Left, Side::Right}) add({JointKind::Ankle, side});
  if (spec.hipsOn())
    for (Side side : {Side::Left, Side::Right}) add({JointKind::Hip, side});
  return joints;
}

}  // namespace

DriverModel buildDriver(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                        const SegmentSet& set, const DriverPosture& posture,
                        const PassiveJointParameters& passive, const interface::GripSpec& grip,
                        const DriverAttachment& at, const DorsiflexionSchedule& ankles) {
  using K = SegmentKind;
  using JK = JointKind;
  DriverModel model(matter, set);
  model.attachment_ = at;
  const Transform X_SH = ~at.X_PS * at.X_PH;  // handlebar in the stance frame
  model.pose_ = solveReferencePose(set, posture, {X_SH * at.grips[0], X_SH * at.grips[1]});

  Builder b(matter, set, model.pose_);
  const Side L = Side::Left, R = Side::Right;
  const bool frontalHips = passive.active && passive.active->hipsOn();
  const auto hip = [&](Side side, bool reverse) {
    if (frontalHips)
      b.frontalHip({JK::Hip, side}, b.seg(K::Pelvis), b.seg(K::Thigh, side), reverse);
    else
      b.joint<MobilizedBody::Pin>({JK::Hip, side}, b.seg(K::Pelvis), b.seg(K::Thigh, side), reverse);
  };
  // Left leg, outboard to inboard from the welded foot.
  b.weld(b.seg(K::Foot, L), at.platform, at.X_PS, at.releasableFeet);
  b.joint<MobilizedBody::Ball>({JK::Ankle, L}, b.seg(K::Calf, L), b.seg(K::Foot, L), true);
  b.holdDorsiflexion();
  b.joint<MobilizedBody::Pin>({JK::Knee, L}, b.seg(K::Thigh, L), b.seg(K::Calf, L), true, true);
  hip(L, true);
  // Trunk and head.
  b.joint<MobilizedBody::Ball>({JK::Lumbar, kMidline}, b.seg(K::Pelvis), b.seg(K::Torso), false);
  b.joint<MobilizedBody::Ball>({JK::Neck, kMidline}, b.seg(K::Torso), b.seg(K::Neck), false);
  b.joint<MobilizedBody::Ball>({JK::Head, kMidline}, b.seg(K::Neck), b.seg(K::Head), false);
  // Right leg down to the calf; the right foot is welded on its own and closed at the ankle.
  hip(R, false);
  b.joint<MobilizedBody::Pin>({JK::Knee, R}, b.seg(K::Thigh, R), b.seg(K::Calf, R), false, true);
  b.weld(b.seg(K::Foot, R), at.platform, at.X_PS, at.releasableFeet);
  {
    const int calf = b.seg(K::Calf, R), foot = b.seg(K::Foot, R);
    // With frontal-plane hips the ankles' spacing is free: a Ball, which also holds a released foot.
    const SimTK::ConstraintIndex ankle =
        frontalHips ? SimTK::Constraint::Ball(b.upd(foot), Vec3(0), b.upd(calf), set.segments[calf].distal)
                          .getConstraintIndex()
                    : SimTK::Constraint::PointOnLine(b.upd(foot), SimTK::UnitVec3(0, 0, 1), Vec3(0), b.upd(calf),
                                                     set.segments[calf].distal)
                          .getConstraintIndex();
    b.closure({JK::Ankle, R}, calf, foot, ankle);
    if (at.releasableFeet && !frontalHips) {
      SimTK::Constraint::Ball ball(b.upd(foot), Vec3(0), b.upd(calf), set.segments[calf].distal);
      ball.setDisabledByDefault(true);
      b.joints().back().afterRelease = ball.getConstraintIndex();
    }
    b.holdDorsiflexion();
  }
  // Free ankles (the ankle channel on) turn under the passive spring and the feedback instead.
  if (!(passive.active && passive.active->anklesOn())) b.lockAnkles(ankles);
  // Arms: shoulder balls, elbow pins and wrist balls; the hands hold the grips through a compliant
  // coupling (interface/grip_coupling.h), so the arms are open chains.
  const Transform X_HS = ~X_SH;
  std::array<interface::GripPoint, 2> grips;
  for (Side side : {L, R}) {
    const int upper = b.seg(K::UpperArm, side), fore = b.seg(K::Forearm, side), hand = b.seg(K::Hand, side);
    b.joint<MobilizedBody::Ball>({JK::Shoulder, side}, b.seg(K::Torso), upper, false);
    b.joint<MobilizedBody::Pin>({JK::Elbow, side}, upper, fore, false);
    b.joint<MobilizedBody::Ball>({JK::Wrist, side}, fore, hand, false);
    interface::GripPoint& g = grips[sideIndex(side)];
    g.hand = b.mobod(hand);
    g.handStation = set.segments[hand].landmark("grip");
    g.handlebar = at.handlebar;
    g.barStation = at.grips[sideIndex(side)];
    g.R_BH0 = (X_HS * model.pose_.X_SB[hand]).R();
  }
  auto* coupling = new interface::GripCoupling(matter, forces, grip, grips);
  SimTK::Force::Custom(forces, coupling);
  model.grip_ = coupling;
  model.reactions_ = MobilizerReactions(forces, matter);

  // Postural torques at every ball joint.
  std::vector<PassiveJoint> passiveJoints;
  for (DriverModel::JointRealisation& r : b.joints()) {
    // A frontal hip's ab/adduction is passive: its spring acts about F's x, the ab/adduction Pin's
    // axis, on the rotation vector's x, which is the ab/adduction angle with the flexion at its
    // reference and within 2 % of it up to 30° of flexion away from it.
    if (isActuated(r.joint.kind) && !r.abduction.isValid()) continue;
    const JointFrames f = jointFrames(set, model.pose_, r.proximal, r.distal);
    const PassiveJointSpec& spec = passive.at(r.joint.kind);
    r.passive = static_cast<int>(passiveJoints.size());
    passiveJoints.push_back({r.joint, b.mobod(r.proximal), b.mobod(r.distal), f.X_PF, f.X_DM,
                             spec.stiffness, spec.damping});
  }
  auto* torques = new PassiveJointTorques(matter, forces, passiveJoints);
  SimTK::Force::Custom(forces, torques);
  model.passive_ = torques;
  model.postural_ = passive.control;
  if (passive.active) {
    auto* feedback = new PosturalFeedbackTorques(forces, feedbackJoints(b, *passive.active));
    SimTK::Force::Custom(forces, feedback);
    model.feedback_ = feedback;
    model.active_ = passive.active;
  }

  // Actuated joints and the joint list in allJoints() order.
  for (const JointId& id : allJoints()) {
    for (const DriverModel::JointRealisation& r : b.joints()) {
      if (!(r.joint == id)) continue;
      model.joints_.push_back(r);
      if (!isActuated(id.kind)) continue;
      ActuatedJoint a;
      a.joint = id;
      a.mobilizer = r.mobilizer;
      a.reversed = r.kind == DriverModel::JointRealisation::Kind::ReverseMobilizer;
      a.referenceAngle = id.kind == JK::Knee  ? posture.kneeFlexion
                         : id.kind == JK::Hip ? posture.hipFlexion
                                              : model.pose_.elbowFlexion[sideIndex(*id.side)];
      model.actuated_.push_back(a);
    }
  }
  model.bodies_ = b.bodies();
  return model;
}

SimTK::MobilizedBodyIndex DriverModel::body(SegmentKind kind, std::optional<Side> side) const {
  return bodies_[segments_.indexOf(kind, side)];
}

const ActuatedJoint& DriverModel::actuated(JointKind kind, Side side) const {
  for (const ActuatedJoint& a : actuated_)
    if (a.joint.kind == kind && a.joint.side == side) return a;
  throw std::out_of_range("no actuated joint " + jointName({kind, side}));
}

double DriverModel::flexion(const SimTK::State& state, JointKind kind, Side side) const {
  const ActuatedJoint& a = actuated(kind, side);
  return a.referenceAngle + matter_->getMobilizedBody(a.mobilizer).getOneQ(state, 0);
}

void DriverModel::releaseFoot(SimTK::State& state, Side side) const {
  if (!attachment_.releasableFeet) throw std::logic_error("releaseFoot: the feet are welded (DriverAttachment)");
  matter_->getMobilizedBody(body(SegmentKind::Foot, side)).unlock(state);
  // The foot's loop (if it closes one) is open now: its ankle becomes a plain ball.
  const int foot = segments_.indexOf(SegmentKind::Foot, side);
  for (const JointRealisation& j : joints_)
    if (j.distal == foot && j.afterRelease.isValid()) {
      matter_->getConstraint(j.constraint).disable(state);
      matter_->getConstraint(j.afterRelease).enable(state);
    }
}

bool DriverModel::footReleased(const SimTK::State& state, Side side) const {
  return attachment_.releasableFeet && !matter_->getMobilizedBody(body(SegmentKind::Foot, side)).isLocked(state);
}

int DriverModel::numConstraintEquations(const SimTK::State& state) const {
  std::set<SimTK::ConstraintIndex> mine;
  for (const JointRealisation& j : joints_)
    for (SimTK::ConstraintIndex ix : {j.constraint, j.lock, j.afterRelease})
      if (ix.isValid()) mine.insert(ix);
  int n = 0;
  for (SimTK::ConstraintIndex ix : mine) {
    int p = 0, v = 0, a = 0;
    matter_->getConstraint(ix).getNumConstraintEquationsInUse(state, p, v, a);
    n += p + v + a;
  }
  return n;
}

double DriverModel::totalMass() const {
  double m = 0;
  for (SimTK::MobilizedBodyIndex ix : bodies_)
    m += matter_->getMobilizedBody(ix).getBody().getDefaultRigidBodyMassProperties().getMass();
  return m;
}

namespace {

/// The mass-weighted mean over `bodies` of `at(body, its mass centre in the body)`, a Vec3 or a pair
/// of them (SpatialVec).
template <class T, class At>
T massWeightedMean(const SimTK::SimbodyMatterSubsystem& matter, const std::vector<SimTK::MobilizedBodyIndex>& bodies,
                   At at) {
  T sum(0);
  double mass = 0;
  for (SimTK::MobilizedBodyIndex ix : bodies) {
    const MobilizedBody& b = matter.getMobilizedBody(ix);
    const SimTK::MassProperties& mp = b.getBody().getDefaultRigidBodyMassProperties();
    sum += mp.getMass() * at(b, mp.getMassCenter());
    mass += mp.getMass();
  }
  return sum / mass;
}

}  // namespace

DriverModel::ComMotion DriverModel::wholeBodyComMotion(const SimTK::State& state) const {
  // One pass, each segment's pose and velocity read once from the state's cache.
  const SimTK::SpatialVec mean = massWeightedMean<SimTK::SpatialVec>(*matter_, bodies_, [&](const MobilizedBody& b, const Vec3& c) {
    const Transform& X_GB = b.getBodyTransform(state);
    const SimTK::SpatialVec& V = b.getBodyVelocity(state);
    const Vec3 r = X_GB.R() * c;
    return SimTK::SpatialVec(X_GB.p() + r, V[1] + V[0] % r);
  });
  return {mean[0], mean[1]};
}

SimTK::Vec3 DriverModel::wholeBodyCom(const SimTK::State& state) const {
  return massWeightedMean<Vec3>(*matter_, bodies_, [&](const MobilizedBody& b, const Vec3& c) {
    return b.findStationLocationInGround(state, c);
  });
}

}  // namespace ridersim::driver
