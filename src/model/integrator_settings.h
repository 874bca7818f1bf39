#pragma once
// Which integrator advances the model, and how: a small value type the simulation stage reads from a
// scenario and turns into a SimTK::Integrator.
//
// Scenarios default to SE2 at the controller period (README, "Speed"): the slip mode of the tires
// (lambda = b_slip/J_wheels, about 1800 1/s for scenario D) is damped by each of its two semi-explicit
// Euler half steps while h/2·lambda < 2, and it needs two derivative evaluations per 1 ms step, where
// RK3 needs three and is stable only to h·lambda = 2.51. Against the adaptive RKM reference of the same
// model it moves scenario D's answers by less than the tolerances (tests/sim/speed_test.cpp).

#include <memory>
#include <string>

#include "core/simbody.h"

namespace ridersim {

enum class IntegratorKind {
  RungeKutta2,        ///< SimTK::RungeKutta2Integrator (2 derivative evaluations per step)
  RungeKutta3,        ///< SimTK::RungeKutta3Integrator (3 + 1 for the error estimate)
  RungeKuttaMerson,   ///< SimTK::RungeKuttaMersonIntegrator (4th order, 5 evaluations)
  /// SimTK::SemiExplicitEuler2Integrator: two semi-explicit Euler half steps (the result) and one full
  /// step for the error estimate, 2 derivative evaluations per step (the full step reuses the last).
  SemiExplicitEuler2,
};

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::RungeKuttaMerson;
  /// [s] fixed step; 0 = adaptive, error-controlled to `accuracy`.
  double fixedStep = 0;
  double accuracy = 1e-3;         ///< relative accuracy (adaptive)
  double constraintTolerance = 1e-8;
};

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system,
                                                  const IntegratorSettings& settings);

/// "RK2", "RK3", "RKM".
std::string integratorName(IntegratorKind kind);

}  // namespace ridersim
