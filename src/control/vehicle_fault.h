#pragma once
// VehicleFault: a fault the vehicle itself raises at a scripted time — a battery near empty, a motor
// over temperature, a sensor out of range — answered with a safety action. It stands for the
// detectors a vehicle has but this model does not simulate, so that their actions can be studied:
// above all the controlled shutdown (SafetyAction::ControlledShutdown: slow down to rest within a
// stated time, hold, then switch the motors off, balance_controller.h), which a vehicle uses when it
// can no longer promise to balance for long.

#include <memory>

#include "control/safety_mode.h"
#include "control/vehicle_fault_settings.h"

namespace ridersim::control {

class VehicleFault : public SafetyMode {
 public:
  VehicleFault(const ControllerMemory& memory, VehicleFaultSettings settings, double period,
               std::shared_ptr<EventLog> log);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  VehicleFaultSettings settings_;
  mutable bool raised_ = false;  // samples come once, in time order
};

}  // namespace ridersim::control
