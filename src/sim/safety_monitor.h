#pragma once
// SafetyMonitor: the safety detector (control/safety_detector.h) as one of the run's monitors
// (sim/run_monitor.h). The detector, below the run, keeps every panic detector's record whether it
// acts or not; this writes those records into the run's safety.panic_detectors.

#include <memory>

#include "control/safety_detector.h"
#include "sim/run_monitor.h"

namespace ridersim {

class SafetyMonitor : public SafetyDetector, public RunMonitor {
 public:
  SafetyMonitor(const SimTK::MultibodySystem& system, const ControllerMemory& memory, PlatformForceFunction force,
                const VehicleSensors& sensors, const SafetySettings& settings, double period,
                std::shared_ptr<EventLog> log);
  /// safety.panic_detectors: every detector's threshold, peak and would-be firing time.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;

 private:
  SafetyMonitor(const SimTK::MultibodySystem& system, const ControllerMemory& memory, PlatformForceFunction force,
                const VehicleSensors& sensors, const SafetySettings& settings, double period,
                std::shared_ptr<EventLog> log, std::shared_ptr<PanicDetectors> record);

  std::shared_ptr<const PanicDetectors> record_;  ///< the detector's own, shared with it
};

}  // namespace ridersim
