#pragma once
// SafetyMonitor: the safety detector (control/safety_detector.h) as one of the run's monitors
// (sim/run_monitor.h). The detector, below the run, keeps every panic detector's record whether it
// acts or not; this writes those records into the run's safety.panic_detectors.

#include <memory>

#include "control/safety_detector.h"
#include "sim/run_monitor.h"

namespace ridersim::sim {

class SafetyMonitor : public control::SafetyDetector, public RunMonitor {
 public:
  SafetyMonitor(const SimTK::MultibodySystem& system, const control::ControllerMemory& memory, control::PlatformForceFunction force,
                const vehicle::VehicleSensors& sensors, const control::SafetySettings& settings, double period,
                std::shared_ptr<control::EventLog> log);
  /// safety.panic_detectors: every detector's threshold, peak and would-be firing time.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;

 private:
  SafetyMonitor(const SimTK::MultibodySystem& system, const control::ControllerMemory& memory, control::PlatformForceFunction force,
                const vehicle::VehicleSensors& sensors, const control::SafetySettings& settings, double period,
                std::shared_ptr<control::EventLog> log, std::shared_ptr<control::PanicDetectors> record);

  std::shared_ptr<const control::PanicDetectors> record_;  ///< the detector's own, shared with it
};

}  // namespace ridersim::sim
