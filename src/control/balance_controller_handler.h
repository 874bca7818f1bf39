#pragma once
// BalanceController: the balance law (control/balance_controller.h) as a Simbody PeriodicEventHandler
// of the vehicle. At each sample it reads the vehicle's sensors and the controller's memory from the
// State, runs the law on them, and writes back the memory and the motors' commands (held until the
// next sample: zero-order hold in the motors' discrete state). All the control lives in the law; this
// is only the wiring to the multibody model.

#include <memory>

#include "control/balance_controller.h"
#include "control/controller_memory.h"
#include "core/simbody.h"
#include "vehicle/vehicle_model.h"

namespace ridersim::control {

class BalanceController : public SimTK::PeriodicEventHandler {
 public:
  BalanceController(const vehicle::VehicleModel& vehicle, const ControllerMemory& memory,
                    BalanceControllerSettings settings, SpeedSetpoint setpoint, ReferenceProfile yawRate,
                    std::shared_ptr<EventLog> log);

  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

  /// Runs one sample now (at state's time): used to set the first command at t = 0.
  void sample(SimTK::State& state) const;

  const BalanceControllerSettings& settings() const { return law_.settings(); }
  /// Wall-clock time spent in the controller's samples [s] (for the benchmark's breakdown).
  double wallTime() const { return wallTime_; }

 private:
  /// The sensors' ideal readings at the state (realized to Stage::Velocity).
  SensorReadings read(const SimTK::State& state) const;

  const vehicle::VehicleModel& vehicle_;
  ControllerMemory memory_;
  BalanceLaw law_;
  std::shared_ptr<EventLog> log_;
  mutable double wallTime_ = 0;
};

}  // namespace ridersim::control
