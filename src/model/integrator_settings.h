#pragma once
// Which integrator advances the model, and how: a small value type the simulation stage reads from a
// scenario and turns into a SimTK::Integrator.
//
// Scenarios default to SE2 at the controller period (src/sim/README.md, "Speed"): the slip mode of the tires
// (lambda = b_slip/J_wheels, about 1800 1/s for scenario D) is damped by each of its two semi-explicit
// Euler half steps while h/2·lambda < 2, and it needs two derivative evaluations per 1 ms step, where
// RK3 needs three and is stable only to h·lambda = 2.51. Against the adaptive RKM reference of the same
// model it moves scenario D's answers by less than the tolerances (tests/sim/speed_test.cpp).

#include <memory>

#include "core/simbody.h"
#include "model/integrator_kind.h"

namespace ridersim::model {

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::RungeKuttaMerson;
  /// [s] fixed step; 0 = adaptive, error-controlled to `accuracy`.
  double fixedStep = 0;
  double accuracy = 1e-3;         ///< relative accuracy (adaptive)
  double constraintTolerance = 1e-8;
};

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system,
                                                  const IntegratorSettings& settings);

}  // namespace ridersim::model
