#include "driver/active_balance.h"

#include <algorithm>
#include <cmath>

#include "driver/driver_model.h"

namespace ridersim::driver {

namespace {

using SimTK::Rotation;
using SimTK::State;
using SimTK::Vec3;

using TorqueValues = SimTK::Value<std::vector<Vec3>>;
using MemoryValue = SimTK::Value<PosturalFeedbackTorques::Memory>;

const Vec3 kUp(0, 1, 0);  // Ground's vertical (gravity along -Y, model/rig.cpp)

/// Rotation vector of R [rad].
Vec3 rotationVector(const Rotation& R) {
  const SimTK::Vec4 aa = R.convertRotationToAngleAxis();
  return aa[0] * Vec3(aa[1], aa[2], aa[3]);
}

/// The stance frame turned level about its heading: x its forward axis projected on the horizontal.
Rotation levelled(const Rotation& R_GS) {
  const Vec3 forward = R_GS.x() - (~R_GS.x() * kUp) * kUp;
  return Rotation(SimTK::UnitVec3(forward), SimTK::XAxis, kUp, SimTK::YAxis);
}

const std::array<SegmentKind, 3> kControlled = {SegmentKind::Torso, SegmentKind::Neck, SegmentKind::Head};

/// A segment's feedback torque on the joint below it, -(K_p e + K_d w) per axis, in the frame the
/// sample's error e and rate w are in (the trunk's, neck's and head's in the level stance frame, the
/// upper arms' in the torso's).
Vec3 segmentTorque(const SegmentFeedback& gains, const Vec3& tilt, const Vec3& rate) {
  return -(gains.orientationGain.elementwiseMultiply(tilt) + gains.rateGain.elementwiseMultiply(rate));
}

/// The moment that leans the body back over the feet when its COM is ahead of them: the body weight's
/// moment (shift x up) of the COM's shift and its rate, each times its gain (the trunk's and the
/// ankles' COM channels).
Vec3 comMoment(const ComFeedback& gains, double weight, const Vec3& shift, const Vec3& rate) {
  return weight * (gains.positionGain * shift + gains.velocityGain * rate) % kUp;
}

}  // namespace

PosturalFeedbackTorques::PosturalFeedbackTorques(const SimTK::GeneralForceSubsystem& forces,
                                                 std::vector<Joint> joints)
    : forces_(forces), joints_(std::move(joints)) {}

void PosturalFeedbackTorques::realizeTopology(State& state) const {
  const SimTK::SubsystemIndex sub = forces_.getMySubsystemIndex();
  torquesIndex_ = state.allocateDiscreteVariable(sub, SimTK::Stage::Dynamics,
                                                 new TorqueValues(std::vector<Vec3>(joints_.size(), Vec3(0))));
  // The memory feeds no force directly (the torques do): changing it invalidates nothing computed.
  memoryIndex_ = state.allocateDiscreteVariable(sub, SimTK::Stage::Report, new MemoryValue(Memory()));
}

const std::vector<Vec3>& PosturalFeedbackTorques::torques(const State& state) const {
  return TorqueValues::downcast(state.getDiscreteVariable(forces_.getMySubsystemIndex(), torquesIndex_)).get();
}

void PosturalFeedbackTorques::setTorques(State& state, const std::vector<Vec3>& torques) const {
  TorqueValues::updDowncast(state.updDiscreteVariable(forces_.getMySubsystemIndex(), torquesIndex_)).upd() = torques;
}

const PosturalFeedbackTorques::Memory& PosturalFeedbackTorques::memory(const State& state) const {
  return MemoryValue::downcast(state.getDiscreteVariable(forces_.getMySubsystemIndex(), memoryIndex_)).get();
}

PosturalFeedbackTorques::Memory& PosturalFeedbackTorques::updMemory(State& state) const {
  return MemoryValue::updDowncast(state.updDiscreteVariable(forces_.getMySubsystemIndex(), memoryIndex_)).upd();
}

void PosturalFeedbackTorques::calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                        SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  const std::vector<Vec3>& tau = torques(state);
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    bodyForces[joints_[k].distal][0] += tau[k];
    bodyForces[joints_[k].proximal][0] -= tau[k];
  }
}

int PosturalFeedback::lagFor(double delay, double period) {
  return std::max(1, static_cast<int>(std::lround(delay / period)));
}

PosturalFeedback::PosturalFeedback(const DriverModel& model, const ActiveBalanceSpec& spec, double gravity,
                                   double period)
    : SimTK::PeriodicEventHandler(period), model_(model), spec_(spec) {
  const std::array<const SegmentFeedback*, 3> segments = {&spec.torso, &spec.neck, &spec.head};
  for (int i = 0; i < 3; ++i) lags_[i] = lagFor(segments[i]->delay, period);
  comLag_ = lagFor(spec.com.delay, period);
  maxLag_ = std::max({lags_[0], lags_[1], lags_[2], comLag_});
  if (spec.shouldersOn()) shoulderLag_ = lagFor(spec.shoulder->delay, period);  // a delay line of its own
  if (spec.anklesOn()) maxLag_ = std::max(maxLag_, ankleLag_ = lagFor(spec.ankle->delay, period));
  if (spec.hipsOn()) maxLag_ = std::max(maxLag_, hipLag_ = lagFor(spec.hip->delay, period));
  activation_ = 1 - std::exp(-period / spec.activationTimeConstant);
  weight_ = model.totalMass() * gravity;
}

PosturalSample PosturalFeedback::sense(const State& state, Vec3& comInStance) const {
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  const DriverAttachment& at = model_.attachment();
  const SimTK::MobilizedBody& platform = matter.getMobilizedBody(at.platform);
  const SimTK::Transform X_GS = platform.getBodyTransform(state) * at.X_PS;
  const Rotation R_L = levelled(X_GS.R());
  const Vec3 w_S = platform.getBodyAngularVelocity(state);
  const SimTK::MobilizedBody& pelvis = matter.getMobilizedBody(model_.body(SegmentKind::Pelvis));
  const Rotation R_GP = pelvis.getBodyRotation(state);
  const Vec3 w_P = pelvis.getBodyAngularVelocity(state);
  const ReferencePose& pose = model_.referencePose();
  const int pelvisIndex = model_.segments().indexOf(SegmentKind::Pelvis, kMidline);
  // Where the plan puts each segment: level in the heading, the pelvis where the legs place it on
  // the feet, the segment in its reference posture on the pelvis. Its rate: the heading's yaw rate
  // plus the pelvis's rate relative to the feet.
  const Rotation R_LP = ~X_GS.R() * R_GP;
  const Vec3 w_planned = (~w_S * kUp) * kUp + R_L * (~X_GS.R() * (w_P - w_S));
  PosturalSample s;
  for (int i = 0; i < 3; ++i) {
    const int seg = model_.segments().indexOf(kControlled[i], kMidline);
    const Rotation R_PB = ~pose.X_SB[pelvisIndex].R() * pose.X_SB[seg].R();
    const SimTK::MobilizedBody& body = matter.getMobilizedBody(model_.body(kControlled[i]));
    const Rotation R_planned = R_L * R_LP * R_PB;
    s.tilt[i] = ~R_L * rotationVector(body.getBodyRotation(state) * ~R_planned);
    s.rate[i] = ~R_L * (body.getBodyAngularVelocity(state) - w_planned);
  }
  // The COM over the feet, in the stance frame, and its rate there.
  const DriverModel::ComMotion comMotion = model_.wholeBodyComMotion(state);
  const Vec3 &com = comMotion.location, &comVelocity = comMotion.velocity;
  const Vec3 r = com - X_GS.p();
  const Vec3 v = comVelocity - platform.findStationVelocityInGround(state, at.X_PS.p());
  comInStance = ~X_GS.R() * r;
  s.comRate = ~X_GS.R() * (v - w_S % r);
  if (spec_.hipsOn()) {
    // Sideways, what matters is the COM over the wheels in space: the platform rolls with the road,
    // and the legs sway to keep the body between the wheels (over the axle's midpoint, which the
    // platform's roll carries sideways under the feet), not square to the platform.
    const Vec3 w_L = (~w_S * kUp) * kUp;  // the level frame turns only in yaw
    const Vec3 r_A = com - platform.getBodyOriginLocation(state);
    const Vec3 v_A = comVelocity - platform.getBodyOriginVelocity(state);
    comInStance[2] = (~R_L * r_A)[2];
    s.comRate[2] = (~R_L * (v_A - w_L % r_A))[2];
  }
  s.comRate[1] = 0;
  return s;
}

ArmSample PosturalFeedback::senseArms(const State& state) const {
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  const ReferencePose& pose = model_.referencePose();
  const SimTK::MobilizedBody& torso = matter.getMobilizedBody(model_.body(SegmentKind::Torso));
  const Rotation R_GT = torso.getBodyRotation(state);
  const Vec3 w_T = torso.getBodyAngularVelocity(state);
  const int torsoIndex = model_.segments().indexOf(SegmentKind::Torso, kMidline);
  ArmSample s;
  for (Side side : kBothSides) {
    const int seg = model_.segments().indexOf(SegmentKind::UpperArm, side);
    const SimTK::MobilizedBody& arm = matter.getMobilizedBody(model_.body(SegmentKind::UpperArm, side));
    const Rotation R_TU = ~R_GT * arm.getBodyRotation(state);
    const Rotation R_TU0 = ~pose.X_SB[torsoIndex].R() * pose.X_SB[seg].R();
    s.tilt[sideIndex(side)] = rotationVector(R_TU * ~R_TU0);
    s.rate[sideIndex(side)] = ~R_GT * (arm.getBodyAngularVelocity(state) - w_T);
  }
  return s;
}

std::vector<Vec3> PosturalFeedback::commands(const State& state, const PosturalFeedbackTorques::Memory& memory,
                                             const Rotation& R_L) const {
  const DelayLine<PosturalSample>& line = memory.line;
  const std::array<const SegmentFeedback*, 3> gains = {&spec_.torso, &spec_.neck, &spec_.head};
  std::vector<Vec3> command;
  for (int i = 0; i < 3; ++i) {
    const PosturalSample& seen = line.lagged(lags_[i]);
    command.push_back(segmentTorque(*gains[i], seen.tilt[i], seen.rate[i]));
  }
  // The COM ahead of the feet leans the trunk back (and, without the hips' channel, its sideways
  // shift leans it sideways: with it, sideways is the hips' task alone, as in standing).
  const PosturalSample& seen = line.lagged(comLag_);
  const Vec3 trunkAxes = spec_.hipsOn() ? Vec3(1, 0, 0) : Vec3(1, 0, 1);
  command[0] += comMoment(spec_.com, weight_, seen.comShift.elementwiseMultiply(trunkAxes),
                          seen.comRate.elementwiseMultiply(trunkAxes));
  for (Vec3& c : command) c = R_L * c;
  if (spec_.shouldersOn()) {
    const Rotation R_GT = model_.matter().getMobilizedBody(model_.body(SegmentKind::Torso)).getBodyRotation(state);
    const ArmSample& arms = memory.arms.lagged(shoulderLag_);
    for (int side = 0; side < 2; ++side)
      command.push_back(R_GT * segmentTorque(*spec_.shoulder, arms.tilt[side], arms.rate[side]));
  }
  if (spec_.anklesOn()) {
    // The same moment leans the body back over the feet at the ankles: half on each calf, so its
    // opposite on each foot, the joint's distal segment.
    const PosturalSample& sway = line.lagged(ankleLag_);
    const Vec3 lean = comMoment(*spec_.ankle, weight_, sway.comShift, sway.comRate);
    for (int side = 0; side < 2; ++side) command.push_back(-0.5 * (R_L * lean));
  }
  if (spec_.hipsOn()) {
    // The sideways part of that moment, half on each thigh: in the legs' four-bar a torque on the
    // thigh against the pelvis sways the legs as one on the calf against the foot would.
    const PosturalSample& sway = line.lagged(hipLag_);
    const Vec3 sideways(0, 0, 1);
    const Vec3 lean = comMoment(*spec_.hip, weight_, sway.comShift.elementwiseMultiply(sideways),
                                sway.comRate.elementwiseMultiply(sideways));
    for (int side = 0; side < 2; ++side) command.push_back(0.5 * (R_L * lean));
  }
  return command;
}

void PosturalFeedback::handleEvent(State& state, SimTK::Real, bool&) const {
  const auto& system = SimTK::MultibodySystem::downcast(model_.matter().getSystem());
  system.realize(state, SimTK::Stage::Velocity);
  const PosturalFeedbackTorques& torques = *model_.feedback();
  Vec3 com;
  PosturalSample now = sense(state, com);
  PosturalFeedbackTorques::Memory& memory = torques.updMemory(state);
  if (!memory.started) {  // the start is the reference: the rider is to hold the posture it starts in
    memory.started = true;
    memory.atStart = now;
    memory.comAtStart = com;
    memory.line = DelayLine<PosturalSample>(maxLag_, PosturalSample{});
    if (spec_.shouldersOn()) {
      memory.armsAtStart = senseArms(state);
      memory.arms = DelayLine<ArmSample>(shoulderLag_, ArmSample{});
    }
  }
  for (int i = 0; i < 3; ++i) now.tilt[i] -= memory.atStart.tilt[i];
  now.comShift = com - memory.comAtStart;
  now.comShift[1] = 0;
  memory.line.push(now);
  if (spec_.shouldersOn()) {
    ArmSample arms = senseArms(state);
    for (int side = 0; side < 2; ++side) arms.tilt[side] -= memory.armsAtStart.tilt[side];
    memory.arms.push(arms);
  }

  const SimTK::MobilizedBody& platform = model_.matter().getMobilizedBody(model_.attachment().platform);
  const Rotation R_L = levelled(platform.getBodyRotation(state) * model_.attachment().X_PS.R());
  std::vector<Vec3> tau = commands(state, memory, R_L);
  const std::vector<Vec3>& before = torques.torques(state);
  for (std::size_t k = 0; k < tau.size(); ++k) tau[k] = before[k] + activation_ * (tau[k] - before[k]);
  torques.setTorques(state, tau);
}

}  // namespace ridersim::driver
