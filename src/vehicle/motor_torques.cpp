#include "vehicle/motor_torques.h"

namespace ridersim::vehicle {

class MotorTorques::Implementation : public SimTK::Force::Custom::Implementation {
 public:
  Implementation(SimTK::GeneralForceSubsystem& forces, const MotorSpec& motor, const MotorShaft& left,
                 const MotorShaft& right)
      : motor_(motor),
        shafts_{left, right},
        commands_{SimTK::Measure::Variable(forces, SimTK::Stage::Dynamics, 0.0),
                  SimTK::Measure::Variable(forces, SimTK::Stage::Dynamics, 0.0)} {}

  const SimTK::Measure::Variable& commandVariable(Side side) const { return commands_[sideIndex(side)]; }

  double shaftSpeed(const SimTK::State& s, Side side) const {
    const MotorShaft& shaft = shafts_[sideIndex(side)];
    return shaft.ratio * shaft.joint.getOneU(s, SimTK::MobilizerUIndex(0));
  }

  MotorOutput output(const SimTK::State& s, Side side) const {
    return limitMotorTorque(motor_, commandVariable(side).getValue(s), shaftSpeed(s, side));
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    for (Side side : kBothSides) {
      const MotorShaft& shaft = shafts_[sideIndex(side)];
      shaft.joint.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0),
                                        shaft.ratio * output(s, side).applied, mobilityForces);
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  MotorSpec motor_;
  MotorShaft shafts_[2];
  SimTK::Measure::Variable commands_[2];
};

MotorTorques::MotorTorques(SimTK::GeneralForceSubsystem& forces, const MotorSpec& motor,
                           const MotorShaft& left, const MotorShaft& right)
    : SimTK::Force::Custom(forces, new Implementation(forces, motor, left, right)) {}

const MotorTorques::Implementation& MotorTorques::impl() const {
  return static_cast<const Implementation&>(getImplementation());
}

void MotorTorques::setCommand(SimTK::State& state, Side side, double torque) const {
  impl().commandVariable(side).setValue(state, torque);
}

double MotorTorques::command(const SimTK::State& state, Side side) const {
  return impl().commandVariable(side).getValue(state);
}

MotorOutput MotorTorques::output(const SimTK::State& state, Side side) const {
  return impl().output(state, side);
}

double MotorTorques::shaftSpeed(const SimTK::State& state, Side side) const {
  return impl().shaftSpeed(state, side);
}

}  // namespace ridersim::vehicle
