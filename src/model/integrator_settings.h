#pragma once
// Which integrator advances the model, and how: a small value type the simulation stage reads from a
// scenario and turns into a SimTK::Integrator.
//
// The default is the outcome of the measurements in the README ("Integrator and step"): the tire slip
// law with v_mus = 0.1 m/s is stiff (wheel-slip time constant J_wheel/b_slip ≈ 0.4 ms with the rotors,
// 0.2 ms without) and the controller samples at 1 kHz, so the step can never usefully exceed 1 ms.

#include <memory>
#include <string>

#include "core/simbody.h"

namespace ridersim {

enum class IntegratorKind {
  RungeKutta2,        ///< SimTK::RungeKutta2Integrator (2 derivative evaluations per step)
  RungeKutta3,        ///< SimTK::RungeKutta3Integrator (3 + 1 for the error estimate)
  RungeKuttaMerson,   ///< SimTK::RungeKuttaMersonIntegrator (4th order, 5 evaluations)
};

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::RungeKutta3;
  /// [s] fixed step; 0 = adaptive, error-controlled to `accuracy`.
  double fixedStep = 1e-3;
  double accuracy = 1e-4;         ///< relative accuracy (adaptive)
  double constraintTolerance = 1e-8;
};

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system,
                                                  const IntegratorSettings& settings);

/// "RK2", "RK3", "RKM".
std::string integratorName(IntegratorKind kind);

}  // namespace ridersim
