#pragma once
// DisturbanceSchedule: the starts and ends of the pushes and gusts (model/external_forces.h) as a
// Simbody ScheduledEventHandler, so that each happens at its stated instant and not at the next
// controller sample. At a start it fixes the force's direction from the vehicle's heading then; at
// both it tells `onEvent(time, k, started)`, which logs disturbance_start / disturbance_end.

#include <functional>

#include "model/external_forces.h"

namespace ridersim::model {

class DisturbanceSchedule : public SimTK::ScheduledEventHandler {
 public:
  DisturbanceSchedule(const SimTK::MultibodySystem& system, const ExternalForces& forces,
                      std::function<void(double, int, bool)> onEvent);
  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const SimTK::MultibodySystem& system_;
  const ExternalForces& forces_;
  std::function<void(double, int, bool)> onEvent_;
};

}  // namespace ridersim::model
