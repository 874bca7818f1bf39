#pragma once
// Shared by the model tests: the shipped vehicle and a way to run a Rig for a while.

#include <functional>

#include "core/paths.h"
#include "model/integrator_settings.h"
#include "model/rig.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::testing {

inline vehicle::VehicleSpec shippedVehicle() { return vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec; }

/// Adaptive Runge-Kutta-Merson at `accuracy`: the reference integrator of the physics tests.
inline model::IntegratorSettings accurate(double accuracy = 1e-6) {
  model::IntegratorSettings s;
  s.kind = model::IntegratorKind::RungeKuttaMerson;
  s.fixedStep = 0;
  s.accuracy = accuracy;
  s.constraintTolerance = 1e-10;
  return s;
}

/// Advances `state` by `duration` [s], calling `observe` (state realized to Acceleration) at the start
/// and every `sample` seconds. Returns the number of integrator steps taken.
inline int advance(SimTK::MultibodySystem& system, SimTK::State& state, double duration,
                   const model::IntegratorSettings& settings, double sample,
                   const std::function<void(const SimTK::State&)>& observe = {}) {
  const std::unique_ptr<SimTK::Integrator> integ = model::makeIntegrator(system, settings);
  SimTK::TimeStepper stepper(system, *integ);
  stepper.initialize(state);
  const double start = state.getTime();
  const int samples = static_cast<int>(std::lround(duration / sample));
  for (int k = 0; k <= samples; ++k) {
    if (k > 0) stepper.stepTo(start + k * sample);
    if (observe) {
      system.realize(stepper.getState(), SimTK::Stage::Acceleration);
      observe(stepper.getState());
    }
  }
  state = stepper.getState();
  return integ->getNumStepsTaken();
}

}  // namespace ridersim::testing
