#include "sim/safety_monitor.h"

#include <utility>

#include "sim/run_results.h"

namespace ridersim::sim {

SafetyMonitor::SafetyMonitor(const SimTK::MultibodySystem& system, const control::ControllerMemory& memory,
                             control::PlatformForceFunction force, const vehicle::VehicleSensors& sensors,
                             const control::SafetySettings& settings, double period, std::shared_ptr<control::EventLog> log)
    : SafetyMonitor(system, memory, std::move(force), sensors, settings, period, std::move(log),
                    std::make_shared<control::PanicDetectors>(settings.panic)) {}

SafetyMonitor::SafetyMonitor(const SimTK::MultibodySystem& system, const control::ControllerMemory& memory,
                             control::PlatformForceFunction force, const vehicle::VehicleSensors& sensors,
                             const control::SafetySettings& settings, double period, std::shared_ptr<control::EventLog> log,
                             std::shared_ptr<control::PanicDetectors> record)
    : control::SafetyDetector(system, memory, std::move(force), sensors, settings, period, std::move(log), record),
      record_(std::move(record)) {}

void SafetyMonitor::writeResults(RunResults& results, const PreparedRun&, RunStatus) const {
  PanicDetectorResults& out = results.safety.panicDetectors;
  out = panicDetectorSlots();
  for (control::PanicDetectorKind k : control::kPanicDetectors) {
    const control::PanicDetectorRecord& r = record_->record(k);
    PanicDetectorResult& slot = out[static_cast<std::size_t>(k)].second;
    slot.threshold = record_->threshold(k);
    if (r.peak > -1e299) slot.peak = r.peak;  // no sample: no peak
    slot.wouldFire = r.fireTime.has_value();
    slot.fireTime = r.fireTime;
  }
}

}  // namespace ridersim::sim
