#pragma once
// The kinds of event a run logs (the EventLog, events.csv's `event` column, summary.json's
// trigger_event and driver_interface counts): one name table, so that the handlers that log an event
// and the outputs that look it up spell it the same way.
//
// One enum for the whole run, because a run has one log and one `event` column, and a C++ enum cannot
// be declared in pieces; it sits in core, below every folder that raises an event. Each group below
// is the events one folder raises, each citing the header that raises it: a folder adds its event to
// its group (and the table), and the outputs need not change.

#include "core/named_enum.h"

namespace ridersim {

enum class RunEventKind {
  // control/: the controller and its safety modes.
  SafetyTriggerPlatformForce,          ///< the platform force rose past the absolute threshold (safety_detector.h)
  SafetyTriggerPlatformForceRelative,  ///< the rise passed its share of the standing force
  SafetyTriggerPlatformForceRate,      ///< dF/dt stayed above its threshold for the debounce time
  SafetyTriggerPitch,                  ///< |chassis pitch| passed the safety limit
  PitchLimitShutdown,                  ///< the chassis pitched back past the shutdown limit (pitch_limit_shutdown.h)
  RiderFootOff,                        ///< a load cell has read no foot for a while: a warning (rider_detection.h)
  RiderAbsent,                         ///< neither has: the rider is gone, the vehicle stops
  TorqueHeadroomWarning,               ///< the motors near saturation (torque_headroom.h)
  TorqueHeadroomSpeedReduction,        ///< ... for longer: the speed is capped
  SpeedLimitTiltBack,                  ///< over the speed limit: the platform tilts back (speed_limiter.h)
  VehicleFault,                        ///< a fault the vehicle answers with a safety action (vehicle_fault.h)
  PoweredOff,                          ///< a controlled shutdown has switched the motors off at rest
  Stopped,                             ///< braked to rest: the controller holds the vehicle there (balance_controller.h)
  // driver/ and interface/: the rider leaving the vehicle (logged by sim/prepare_run.cpp when told).
  StepOff,                     ///< the rider lets go of the vehicle, a foot and the hands or the last foot (driver/step_off.h)
  GripRelease,                 ///< a hand let go of its grip (interface/grip_coupling.h)
  // model/: the scenario's disturbances (logged by sim/prepare_run.cpp when told).
  DisturbanceStart,            ///< a push or a gust begins (model/disturbance_schedule.h)
  DisturbanceEnd,              ///< ... its force is back to zero
  // sim/: the run's monitors.
  FootLiftOff,                 ///< a foot would pull on the platform or tip (sim/interface_monitor.h)
  FootSlip,                    ///< a foot's shear exceeds friction
  FootContactRestored,         ///< a foot stands again after lifting or slipping
  WheelAirborne,               ///< a wheel's tire has lost all load (sim/homologation_monitor.h)
  WheelLanded,                 ///< ... and carries load again
  Fell,                        ///< the vehicle fell: the run ends (sim/fault_monitor.h)
  Diverged,                    ///< the state is no longer finite: the run ends
};

template <>
struct EnumNames<RunEventKind> {
  static constexpr std::array<std::pair<RunEventKind, std::string_view>, 24> table{{
      {RunEventKind::SafetyTriggerPlatformForce, "safety_trigger_platform_force"},
      {RunEventKind::SafetyTriggerPlatformForceRelative, "safety_trigger_platform_force_relative"},
      {RunEventKind::SafetyTriggerPlatformForceRate, "safety_trigger_platform_force_rate"},
      {RunEventKind::SafetyTriggerPitch, "safety_trigger_pitch"},
      {RunEventKind::PitchLimitShutdown, "pitch_limit_shutdown"},
      {RunEventKind::RiderFootOff, "rider_foot_off"},
      {RunEventKind::RiderAbsent, "rider_absent"},
      {RunEventKind::TorqueHeadroomWarning, "torque_headroom_warning"},
      {RunEventKind::TorqueHeadroomSpeedReduction, "torque_headroom_speed_reduction"},
      {RunEventKind::SpeedLimitTiltBack, "speed_limit_tilt_back"},
      {RunEventKind::VehicleFault, "vehicle_fault"},
      {RunEventKind::PoweredOff, "powered_off"},
      {RunEventKind::Stopped, "stopped"},
      {RunEventKind::StepOff, "step_off"},
      {RunEventKind::GripRelease, "grip_release"},
      {RunEventKind::DisturbanceStart, "disturbance_start"},
      {RunEventKind::DisturbanceEnd, "disturbance_end"},
      {RunEventKind::FootLiftOff, "foot_lift_off"},
      {RunEventKind::FootSlip, "foot_slip"},
      {RunEventKind::FootContactRestored, "foot_contact_restored"},
      {RunEventKind::WheelAirborne, "wheel_airborne"},
      {RunEventKind::WheelLanded, "wheel_landed"},
      {RunEventKind::Fell, "fell"},
      {RunEventKind::Diverged, "diverged"},
  }};
};

}  // namespace ridersim
