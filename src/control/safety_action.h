#pragma once
// What a safety mode can make the vehicle do (control/safety_mode.h carries it out): a kind with one
// name table, so that the scenario keys and the event log spell it alike; and the events that call
// for it. No Simbody here: the scenario's specs include it.

#include "core/named_enum.h"
#include "core/run_event_kind.h"

namespace ridersim::control {

/// What a safety mode can make the vehicle do.
enum class SafetyAction {
  BrakeToStop,         ///< ramp the speed reference to zero at the safety deceleration, then hold (today's)
  Shutdown,            ///< command no torque: the balance ends (the pitch limit)
  SpeedCap,            ///< limit the riding speed reference to the event's value [m/s] (the torque headroom)
  TiltBack,            ///< hold the chassis at the event's pitch [rad] (< 0: back; the speed limiter)
  ControlledShutdown,  ///< be at rest within the event's value [s], hold, then command no torque (a fault)
};

}  // namespace ridersim::control

namespace ridersim {

template <>
struct EnumNames<control::SafetyAction> {
  static constexpr std::array<std::pair<control::SafetyAction, std::string_view>, 5> table{
      {{control::SafetyAction::BrakeToStop, "brake_to_stop"},
       {control::SafetyAction::Shutdown, "shutdown"},
       {control::SafetyAction::SpeedCap, "speed_cap"},
       {control::SafetyAction::TiltBack, "tilt_back"},
       {control::SafetyAction::ControlledShutdown, "controlled_shutdown"}}};
};

}  // namespace ridersim

namespace ridersim::control {

/// The events that put the vehicle in its safety state, in the order a summary reports the first.
inline constexpr RunEventKind kSafetyTriggers[] = {
    RunEventKind::SafetyTriggerPlatformForce, RunEventKind::SafetyTriggerPlatformForceRelative,
    RunEventKind::SafetyTriggerPlatformForceRate, RunEventKind::SafetyTriggerPitch, RunEventKind::RiderAbsent,
    RunEventKind::PitchLimitShutdown, RunEventKind::VehicleFault};

}  // namespace ridersim::control
