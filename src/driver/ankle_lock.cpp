#include "driver/ankle_lock.h"

#include <cmath>

namespace ridersim::driver {

namespace {

using SimTK::Array_;
using SimTK::ConstrainedBodyIndex;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;

class AnkleLockImplementation : public SimTK::Constraint::Custom::Implementation {
 public:
  AnkleLockImplementation(const std::vector<LockedAnkle>& ankles, DorsiflexionSchedule schedule)
      : Implementation(ankles.front().foot->updMatterSubsystem(), 1, 0, 0), schedule_(std::move(schedule)) {
    for (const LockedAnkle& a : ankles)
      ankles_.push_back({addConstrainedBody(*a.foot), addConstrainedBody(*a.calf), a.angle0});
    weight_ = 1.0 / static_cast<double>(ankles_.size());
  }
  Implementation* clone() const override { return new AnkleLockImplementation(*this); }

  void calcPositionErrors(const State& s, const Array_<SimTK::Transform, ConstrainedBodyIndex>& X_AB,
                          const Array_<SimTK::Real, SimTK::ConstrainedQIndex>&,
                          Array_<SimTK::Real>& perr) const override {
    const DorsiflexionSample d = delta(s);
    perr[0] = 0;
    for (const Ankle& k : ankles_) {
      const Vec3 b = getBodyRotation(X_AB, k.foot).x(), f = getBodyRotation(X_AB, k.calf).y();
      perr[0] += weight_ * (~b * f - std::cos(k.angle0 - d.angle));
    }
  }

  void calcPositionDotErrors(const State& s, const Array_<SpatialVec, ConstrainedBodyIndex>& V_AB,
                             const Array_<SimTK::Real, SimTK::ConstrainedQIndex>&,
                             Array_<SimTK::Real>& pverr) const override {
    const DorsiflexionSample d = delta(s);
    pverr[0] = 0;
    for (const Ankle& k : ankles_) {
      const Vec3 b = getBodyRotationFromState(s, k.foot).x(), f = getBodyRotationFromState(s, k.calf).y();
      const Vec3 w = getBodyAngularVelocity(V_AB, k.calf) - getBodyAngularVelocity(V_AB, k.foot);
      // d/dt cos(angle0 - delta) = sin(angle0 - delta)·delta'
      pverr[0] += weight_ * (~w * (f % b) - std::sin(k.angle0 - d.angle) * d.rate);
    }
  }

  void calcPositionDotDotErrors(const State& s, const Array_<SpatialVec, ConstrainedBodyIndex>& A_AB,
                                const Array_<SimTK::Real, SimTK::ConstrainedQIndex>&,
                                Array_<SimTK::Real>& paerr) const override {
    const DorsiflexionSample d = delta(s);
    paerr[0] = 0;
    for (const Ankle& k : ankles_) {
      const Vec3 b = getBodyRotationFromState(s, k.foot).x(), f = getBodyRotationFromState(s, k.calf).y();
      const Vec3 wB = getBodyAngularVelocityFromState(s, k.foot), wF = getBodyAngularVelocityFromState(s, k.calf);
      const Vec3 a = getBodyAngularAcceleration(A_AB, k.calf) - getBodyAngularAcceleration(A_AB, k.foot);
      const Vec3 bDot = wB % b, fDot = wF % f;
      const double theta = k.angle0 - d.angle;
      // d²/dt² cos(theta) with theta' = -delta', theta'' = -delta''
      paerr[0] += weight_ * (~a * (f % b) + ~(wF - wB) * (fDot % b + f % bDot) +
                             std::cos(theta) * d.rate * d.rate - std::sin(theta) * d.acceleration);
    }
  }

  void addInPositionConstraintForces(const State& s, const Array_<SimTK::Real>& multipliers,
                                     Array_<SpatialVec, ConstrainedBodyIndex>& bodyForcesInA,
                                     Array_<SimTK::Real, SimTK::ConstrainedQIndex>&) const override {
    for (const Ankle& k : ankles_) {
      const Vec3 b = getBodyRotationFromState(s, k.foot).x(), f = getBodyRotationFromState(s, k.calf).y();
      const Vec3 torque = weight_ * multipliers[0] * (f % b);
      addInBodyTorque(s, k.calf, torque, bodyForcesInA);
      addInBodyTorque(s, k.foot, -torque, bodyForcesInA);
    }
  }

 private:
  struct Ankle {
    ConstrainedBodyIndex foot, calf;
    double angle0;
  };
  DorsiflexionSample delta(const State& s) const {
    return schedule_ ? schedule_(s.getTime()) : DorsiflexionSample{};
  }

  std::vector<Ankle> ankles_;
  double weight_ = 1;
  DorsiflexionSchedule schedule_;
};

}  // namespace

AnkleLock::AnkleLock(const std::vector<LockedAnkle>& ankles, DorsiflexionSchedule schedule)
    : SimTK::Constraint::Custom(new AnkleLockImplementation(ankles, std::move(schedule))) {}

}  // namespace ridersim::driver
