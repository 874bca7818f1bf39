#pragma once
// Which integrator advances the model, and how: a small value type the simulation stage reads from a
// scenario and turns into a SimTK::Integrator.
//
// The default is the outcome of the measurements in the README ("Integrator and step", from
// tests/model/integrator_benchmark.cpp). The tire's slip law with v_mus = 0.1 m/s is stiff: the
// wheel-spin mode decays at lambda = b_slip/J_wheels ≈ 643/0.279 ≈ 2300 1/s with the rotors (4600 1/s
// without), and a 1 kHz controller caps the step at 1 ms anyway. At h = 1 ms, h·lambda = 2.3 exceeds
// RK2's real-axis stability limit (2): RK2 at 1 ms diverges. RK3 (limit 2.5) is stable but only just,
// and not at all without rotor inertia. Error-controlled RKM at accuracy 1e-3 takes ~1 step per ms
// (5 realizations), is 30 times more accurate than RK3 at 1 ms for 1.7 times its cost, and shortens
// its steps by itself when a stiffer tire or lighter rotor needs it, instead of diverging.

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
