#include "model/integrator_settings.h"

namespace ridersim::model {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system,
                                                  const IntegratorSettings& settings) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (settings.kind) {
    case IntegratorKind::RungeKutta2: integ = std::make_unique<SimTK::RungeKutta2Integrator>(system); break;
    case IntegratorKind::RungeKutta3: integ = std::make_unique<SimTK::RungeKutta3Integrator>(system); break;
    case IntegratorKind::RungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::SemiExplicitEuler2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
  }
  if (settings.fixedStep > 0) integ->setFixedStepSize(settings.fixedStep);
  integ->setAccuracy(settings.accuracy);
  integ->setConstraintTolerance(settings.constraintTolerance);
  return integ;
}

}  // namespace ridersim::model
