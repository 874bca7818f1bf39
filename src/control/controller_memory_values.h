#pragma once
// The controller's memory between samples as plain values: what the balance law reads and updates at
// each sample (control/balance_controller.h). A run keeps them in the Simbody State
// (control/controller_memory.h); a test of the law keeps them in a local variable.

#include <array>
#include <limits>

#include "control/riderless_stop.h"
#include "core/named_enum.h"

namespace ridersim::control {

/// Riding follows the set-point. The safety states: Braking ramps the speed reference to zero,
/// Stopped holds the vehicle where it came to rest, Shutdown commands no torque (the balance ends).
/// timeseries.csv's `mode` column is the number.
enum class ControllerMode { Riding = 0, Braking = 1, Stopped = 2, Shutdown = 3 };

}  // namespace ridersim::control

namespace ridersim {

template <>
struct EnumNames<control::ControllerMode> {
  static constexpr std::array<std::pair<control::ControllerMode, std::string_view>, 4> table{
      {{control::ControllerMode::Riding, "riding"},
       {control::ControllerMode::Braking, "braking"},
       {control::ControllerMode::Stopped, "stopped"},
       {control::ControllerMode::Shutdown, "shutdown"}}};
};

}  // namespace ridersim

namespace ridersim::control {

/// What only the product controller keeps between samples (control/product_law.h).
struct ProductMemoryValues {
  bool started = false;                 ///< the first sample has set the values below
  double speedEstimate = 0;             ///< v_hat [m/s]
  double positionEstimate = 0;          ///< x_hat [m]
  double accelerometerVelocity = 0;     ///< the accelerometer's integral at the last sample [m/s]
  double accelerometerVerticalVelocity = 0;  ///< its vertical channel's integral at the last sample [m/s]
  /// The base's vertical acceleration over the last sample as the vertical channel reads it, noise
  /// included [m/s²]: what the safety detector takes out of the platform force (safety_detector.h).
  double baseVerticalAcceleration = 0;
  std::array<double, 2> wheelSpeed{};   ///< absolute wheel speeds at the last sample, by sideIndex() [rad/s]
  double riderlessSince = -1;           ///< when the law first saw the memory riderless [s]; < 0: not yet
  /// Until when the safety detector reads the platform force as an obstacle's, not the rider's [s]
  /// (product_law.h: the obstacle gate); -infinity: never.
  double obstacleGateUntil = -std::numeric_limits<double>::infinity();
  double headingError = 0;              ///< the yaw loop's integral of r_ref - r (control/yaw_loop.h) [rad]
  /// Each wheel's relative acceleration as traction control's spin gate reads it, low-passed
  /// (control/traction_control.h), by sideIndex() [m/s²].
  std::array<double, 2> spinAcceleration{};
  /// The riderless stop, planned once at the braking's start from the speed estimate then
  /// (control/riderless_stop.h; product_law.cpp); stopPlanned: it has been.
  bool stopPlanned = false;
  RiderlessStop::Plan stopPlan;
};

/// The values ControllerMemory keeps (its accessors say what each means).
struct ControllerMemoryValues {
  ControllerMode mode = ControllerMode::Riding;
  double speedReference = 0, positionReference = 0, accelerationReference = 0;  ///< [m/s, m, m/s²]
  double yawRateReference = 0;                                                  ///< [rad/s]
  double brakingStartTime = 0, brakingStartSpeed = 0, brakingStartPosition = 0;  ///< [s, m/s, m]
  double brakingDeadline = std::numeric_limits<double>::infinity();             ///< [s]
  double stopTime = 0;                                                          ///< [s]
  double totalTorque = 0, differentialTorque = 0;                               ///< [N·m]
  double speedCap = std::numeric_limits<double>::infinity();                    ///< [m/s]
  double pitchReference = 0;                                                    ///< [rad]
  bool riderless = false;
  /// Since when both load cells have read no foot [s] (rider_detection.h); < 0: a foot is on. Before
  /// rider_absent confirms it the product law already balances the vehicle alone on its riderless gains.
  double feetOffSince = -1;
  ProductMemoryValues product;
};

}  // namespace ridersim::control
