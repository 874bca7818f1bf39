#include "control/balance_controller_handler.h"

#include <chrono>

namespace ridersim::control {

BalanceController::BalanceController(const vehicle::VehicleModel& vehicle, const ControllerMemory& memory,
                                     BalanceControllerSettings settings, SpeedSetpoint setpoint,
                                     ReferenceProfile yawRate, std::shared_ptr<EventLog> log)
    : SimTK::PeriodicEventHandler(settings.period()),
      vehicle_(vehicle),
      memory_(memory),
      law_(settings, std::move(setpoint), std::move(yawRate), vehicle.gearRatio()),
      log_(std::move(log)) {}

SensorReadings BalanceController::read(const SimTK::State& state) const {
  const vehicle::VehicleSensors& sensors = vehicle_.sensors();
  const vehicle::ImuReading imu = sensors.imu(state);
  SensorReadings in;
  in.time = state.getTime();
  in.pitch = imu.pitch;
  in.pitchRate = imu.pitchRate;
  in.yawRate = imu.yawRate;
  const vehicle::AccelerometerReading accelerometer = sensors.accelerometer(state);
  in.accelerometerVelocity = accelerometer.velocity;
  in.accelerometerVerticalVelocity = accelerometer.verticalVelocity;
  for (Side side : kBothSides) {
    const vehicle::EncoderReading r = sensors.encoder(state, side);
    in.wheelAngle[sideIndex(side)] = r.wheelAngle;
    in.wheelSpeed[sideIndex(side)] = r.wheelSpeed;
  }
  return in;
}

void BalanceController::sample(SimTK::State& state) const {
  vehicle_.chassis().getMatterSubsystem().getSystem().realize(state, SimTK::Stage::Velocity);
  ControllerMemoryValues memory = memory_.values(state);
  const MotorCommands command = law_.sample(read(state), memory, *log_);
  memory_.setSampleValues(state, memory);
  for (Side side : kBothSides) vehicle_.motors().setCommand(state, side, command.shaftTorque[sideIndex(side)]);
}

void BalanceController::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  const auto start = std::chrono::steady_clock::now();
  sample(state);
  wallTime_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ridersim::control
