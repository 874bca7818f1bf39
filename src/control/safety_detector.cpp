#include "control/safety_detector.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ridersim::control {

namespace {
const double kDegree = SimTK::Pi / 180;
}

double crossingTime(const SampledExcess& before, const SampledExcess& after) {
  if (before.value >= 0 || after.value <= before.value) return after.time;
  return before.time + (after.time - before.time) * (-before.value) / (after.value - before.value);
}

RunEventKind triggerEventOf(PanicDetectorKind kind) {
  switch (kind) {
    case PanicDetectorKind::Relative: return RunEventKind::SafetyTriggerPlatformForceRelative;
    case PanicDetectorKind::Rate: return RunEventKind::SafetyTriggerPlatformForceRate;
    default: return RunEventKind::SafetyTriggerPlatformForce;
  }
}

SafetyDetector::SafetyDetector(const SimTK::MultibodySystem& system, const ControllerMemory& memory,
                               PlatformForceFunction force, const vehicle::VehicleSensors& sensors, SafetySettings settings,
                               double period, std::shared_ptr<EventLog> log, std::shared_ptr<PanicDetectors> record)
    : SafetyMode(memory, period, std::move(log)),
      system_(system),
      force_(std::move(force)),
      sensors_(sensors),
      settings_(std::move(settings)),
      detectors_(std::move(record)) {}

namespace {

std::string describe(PanicDetectorKind kind, const PanicDetectors& d) {
  const PanicDetectorRecord& r = d.record(kind);
  const PanicDetectorSettings& s = d.settings();
  switch (kind) {
    case PanicDetectorKind::Relative:
      return fmt::format("platform force rose {:.3f} of the standing {:.1f} N: threshold {:.3f}", r.valueAtFire,
                         s.staticForce, s.relativeRiseThreshold);
    case PanicDetectorKind::Rate:
      return fmt::format("platform force rose at {:.0f} N/s or more for {:.0f} ms: threshold {:.0f} N/s",
                         r.valueAtFire, s.forceRateDebounce * 1e3, s.forceRateThreshold);
    default:
      return fmt::format("platform force rose {:.1f} N above standing ({:.1f} N): threshold {:.0f} N", r.valueAtFire,
                         s.staticForce, s.forceRiseThreshold);
  }
}

}  // namespace

void SafetyDetector::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  if (memory().safetyActive(state)) return;  // acts once; the record is of the rider before any action
  system_.realize(state, SimTK::Stage::Acceleration);
  const double t = state.getTime();
  // A rider carried up a kerb pushes on the platform with the base's acceleration: that is the
  // vehicle's motion, not the rider's own (safety_detector.h, the base's acceleration).
  const double force = force_(state) - settings_.baseAccelerationMass * memory().baseVerticalAcceleration(state);
  const std::vector<PanicDetectorKind> fired = detectors_->sample(t, force);
  // The first acting detector to trip is pending; it brakes once it has been confirmed (no obstacle
  // gate opened within obstacleConfirm of the trip: braking as it fires, from the trip's crossing time),
  // or, if a gate opened, at the first sample after the gate with its statistic still past its threshold.
  for (PanicDetectorKind kind : fired) {
    if (pending_ || std::find(settings_.acting.begin(), settings_.acting.end(), kind) == settings_.acting.end()) continue;
    pending_ = kind;
    pendingSince_ = t;
  }
  if (pending_) {
    const PanicDetectorKind kind = *pending_;
    const PanicDetectorRecord& r = detectors_->record(kind);
    if (t < memory().obstacleGateUntil(state)) {
      pendingGated_ = true;
    } else if (!pendingGated_ && t >= pendingSince_ + settings_.obstacleConfirm - 1e-9) {
      act(state, SafetyAction::BrakeToStop, *r.fireTime, triggerEventOf(kind), r.valueAtFire,
          fmt::format("{} ({} detector); braking from the sample at {:.3f} s", describe(kind, *detectors_),
                      nameOf(kind), t));
      return;
    } else if (pendingGated_ && r.statistic >= detectors_->threshold(kind)) {
      act(state, SafetyAction::BrakeToStop, t, triggerEventOf(kind), r.statistic,
          fmt::format("{} ({} detector) and still past it after an obstacle's gate; braking from the sample at "
                      "{:.3f} s", describe(kind, *detectors_), nameOf(kind), t));
      return;
    }
  }
  if (!settings_.pitchLimit) return;
  const double pitch = sensors_.imu(state).pitch;
  const SampledExcess tilt{t, std::abs(pitch) - *settings_.pitchLimit};
  const SampledExcess tiltBefore = lastPitch_.value_or(tilt);
  lastPitch_ = tilt;
  if (tilt.value >= 0)
    act(state, SafetyAction::BrakeToStop, crossingTime(tiltBefore, tilt), RunEventKind::SafetyTriggerPitch,
        pitch / kDegree,
        fmt::format("chassis pitch {:.2f}° passed the {:.1f}° limit; braking from the sample at {:.3f} s",
                    pitch / kDegree, *settings_.pitchLimit / kDegree, t));
}

}  // namespace ridersim::control
