#pragma once
// StepOff: the rider leaves the vehicle at the scenario's times (step_off_spec.h). At `time` the left
// foot (the root of the driver's tree) and both hands let go, and the ground support holds the pelvis
// where it is on the platform, the rider standing on the right foot; `secondFootDelay` later the right
// foot leaves too and the support takes the rider down and back onto the ground (dismount_support.h).
// A foot leaves by unlocking its Free mobilizer (driver_model.h, DriverAttachment::releasableFeet):
// from then on nothing ties it to the platform, and its load cell reads zero.
//
// A Simbody ScheduledEventHandler, so that the release happens at the stated instants and not at the
// next controller sample; unlocking a mobilizer is an Instance-stage change, after which the time
// stepper re-initialises the integrator.

#include <functional>

#include "driver/dismount_support.h"
#include "driver/driver_model.h"

namespace ridersim::driver {

class StepOff : public SimTK::ScheduledEventHandler {
 public:
  /// `onLeave(time, what)` hears of each release ("left foot and hands", "right foot").
  StepOff(const DriverModel& model, const DismountSupport& support, StepOffSpec spec,
          std::function<void(double, const std::string&)> onLeave);
  SimTK::Real getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const DriverModel& model_;
  const DismountSupport& support_;
  StepOffSpec spec_;
  std::function<void(double, const std::string&)> onLeave_;
};

}  // namespace ridersim::driver
