#include "model/prescribed_motion.h"

namespace ridersim::model {

namespace {

class TrajectoryMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit TrajectoryMotion(motion::JointTrajectory trajectory) : trajectory_(std::move(trajectory)) {}
  TrajectoryMotion* clone() const override { return new TrajectoryMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = trajectory_.sample(s.getTime()).angle;
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
    qdot[0] = trajectory_.sample(s.getTime()).velocity;
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int, SimTK::Real* qdotdot) const override {
    qdotdot[0] = trajectory_.sample(s.getTime()).acceleration;
  }

 private:
  motion::JointTrajectory trajectory_;
};

}  // namespace

SimTK::Motion::Custom prescribe(SimTK::MobilizedBody& mobilizer, const motion::JointTrajectory& trajectory) {
  return SimTK::Motion::Custom(mobilizer, new TrajectoryMotion(trajectory));
}

}  // namespace ridersim::model
