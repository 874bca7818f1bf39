#pragma once
// The vehicle's sensors (paper, section II): an encoder on each motor shaft and an IMU (MPU-6050) on
// the handlebar column. Readings are ideal functions of a State (realized to Stage::Velocity), except
// for the encoder's optional quantisation.
//
// Sign conventions match the planar model (control/planar_model.h): pitch theta and wheel rotation are
// positive in the same rotational sense, about -z (the vehicle's left): a forward pitch (handlebar
// moving forward) and a forward-rolling wheel are both positive.
// - Encoder: the rotor angle and speed relative to the chassis (the stator), positive forward; the
//   wheel angle relative to the chassis follows through the gear ratio (rotor angle / N). The planar
//   model's phi is the wheel's absolute angle, phi = wheel angle relative to the chassis + theta.
// - IMU attitude: the chassis orientation R_GC = R_y(yaw)·R_z(-pitch)·R_x(roll) (body-fixed sequence:
//   yaw about the vertical, then pitch, then roll about the forward axis). Yaw is positive turning
//   left (about +y), roll positive leaning right (about +x).
// - IMU rates: the gyro's angular velocity in the chassis frame: roll rate w_x, yaw rate w_y and pitch
//   rate -w_z.

#include "core/simbody.h"
#include "core/side.h"

namespace ridersim::vehicle {

struct EncoderReading {
  long long counts = 0;   ///< whole counts (0 for an ideal encoder)
  double rotorAngle = 0;  ///< [rad] relative to the chassis, quantised to the counts if not ideal
  double rotorSpeed = 0;  ///< [rad/s] relative to the chassis
  double wheelAngle = 0;  ///< [rad] relative to the chassis: rotorAngle / N
  double wheelSpeed = 0;  ///< [rad/s] relative to the chassis: rotorSpeed / N
};

struct ImuReading {
  double pitch = 0, roll = 0, yaw = 0;               ///< [rad]
  double pitchRate = 0, rollRate = 0, yawRate = 0;   ///< [rad/s], chassis frame
};

/// The longitudinal accelerometer in the base, at the axle midpoint, attitude-compensated (as an IMU's
/// fusion gives the acceleration along the heading in the ground's horizontal plane), read as its
/// integral: the axle's horizontal speed along the heading [m/s]. Only its increments between samples
/// are an accelerometer's information (a delta-velocity output); the product controller uses nothing else.
/// Its vertical channel likewise: the axle midpoint's velocity along the ground's vertical (the IMU's
/// vertical axis, attitude-compensated and less gravity), read as its integral.
struct AccelerometerReading {
  double velocity = 0;          ///< along the heading [m/s]
  double verticalVelocity = 0;  ///< up [m/s]
};

class VehicleSensors {
 public:
  /// `shafts[side]`: the rotor's pin (ratio 1) or, without rotor bodies, the wheel's (ratio N).
  VehicleSensors(const SimTK::MobilizedBody& chassis, const SimTK::MobilizedBody shafts[2],
                 const double shaftRatios[2], double gearRatio, int countsPerRev);

  EncoderReading encoder(const SimTK::State& state, Side side) const;
  ImuReading imu(const SimTK::State& state) const;
  AccelerometerReading accelerometer(const SimTK::State& state) const;
  int countsPerRev() const { return countsPerRev_; }

 private:
  SimTK::MobilizedBody chassis_;
  SimTK::MobilizedBody shafts_[2];
  double shaftRatios_[2];
  double gearRatio_;
  int countsPerRev_;
};

}  // namespace ridersim::vehicle
