#pragma once
// The integration methods a scenario can choose (simulation.integrator), and their names there and in
// summary.json. Apart from integrator_settings.h so that a scenario names one without Simbody.

#include "core/named_enum.h"

namespace ridersim::model {

enum class IntegratorKind {
  RungeKutta2,        ///< SimTK::RungeKutta2Integrator (2 derivative evaluations per step)
  RungeKutta3,        ///< SimTK::RungeKutta3Integrator (3 + 1 for the error estimate)
  RungeKuttaMerson,   ///< SimTK::RungeKuttaMersonIntegrator (4th order, 5 evaluations)
  /// SimTK::SemiExplicitEuler2Integrator: two semi-explicit Euler half steps (the result) and one full
  /// step for the error estimate, 2 derivative evaluations per step (the full step reuses the last).
  SemiExplicitEuler2,
};

/// In the order scenario errors list them: the default first.
}  // namespace ridersim::model

namespace ridersim {

template <>
struct EnumNames<model::IntegratorKind> {
  static constexpr std::array<std::pair<model::IntegratorKind, std::string_view>, 4> table{{
      {model::IntegratorKind::SemiExplicitEuler2, "se2"},
      {model::IntegratorKind::RungeKutta2, "rk2"},
      {model::IntegratorKind::RungeKutta3, "rk3"},
      {model::IntegratorKind::RungeKuttaMerson, "rkm"},
  }};
};

}  // namespace ridersim

