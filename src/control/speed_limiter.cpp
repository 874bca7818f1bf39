#include "control/speed_limiter.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/units.h"

namespace ridersim::control {

SpeedLimiter::SpeedLimiter(const ControllerMemory& memory, SpeedLimiterSettings settings, double period,
                           std::shared_ptr<EventLog> log)
    : SafetyMode(memory, period, std::move(log)), settings_(settings) {}

void SpeedLimiter::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  const bool riding = !memory().safetyActive(state);
  const double speed = memory().speedReference(state), excess = speed - settings_.speedLimit;
  const double dt = getEventInterval();
  // The integral stops growing once the tilt is at its bound (no wind-up) and empties below the limit.
  const double now = memory().pitchReference(state);  // <= 0: back
  if (riding && (excess < 0 || -now < settings_.maxTilt)) integral_ = std::max(0.0, integral_ + excess * dt);
  if (!riding) integral_ = 0;
  const double law = settings_.gain * (speed - settings_.onsetSpeed() + integral_ / settings_.integralTime);
  const double target = riding ? -std::clamp(law, 0.0, settings_.maxTilt) : 0.0;
  const double step = settings_.rate * dt;
  const double next = now + std::clamp(target - now, -step, step);
  if (now == 0 && next < 0) {  // a tilt-back begins
    act(state, SafetyAction::TiltBack, state.getTime(), RunEventKind::SpeedLimitTiltBack, next,
        fmt::format("set-point {:.2f} m/s, past the onset at {:.2f} m/s of the {:.2f} m/s limit: the platform tilts "
                    "back (up to {:.1f}°)",
                    speed, settings_.onsetSpeed(), settings_.speedLimit, settings_.maxTilt / units::kDegree));
    return;
  }
  memory().setPitchReference(state, next);
}

}  // namespace ridersim::control
