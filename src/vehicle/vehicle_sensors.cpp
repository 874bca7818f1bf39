#include "vehicle/vehicle_sensors.h"

#include <cmath>

namespace ridersim::vehicle {

VehicleSensors::VehicleSensors(const SimTK::MobilizedBody& chassis, const SimTK::MobilizedBody shafts[2],
                               const double shaftRatios[2], double gearRatio, int countsPerRev)
    : chassis_(chassis),
      shafts_{shafts[0], shafts[1]},
      shaftRatios_{shaftRatios[0], shaftRatios[1]},
      gearRatio_(gearRatio),
      countsPerRev_(countsPerRev) {}

EncoderReading VehicleSensors::encoder(const SimTK::State& s, Side side) const {
  const int k = sideIndex(side);
  const double angle = shaftRatios_[k] * shafts_[k].getOneQ(s, SimTK::MobilizerQIndex(0));
  EncoderReading r;
  r.rotorAngle = angle;
  if (countsPerRev_ > 0) {
    const double countAngle = 2 * SimTK::Pi / countsPerRev_;
    r.counts = static_cast<long long>(std::floor(angle / countAngle));
    r.rotorAngle = r.counts * countAngle;
  }
  r.rotorSpeed = shaftRatios_[k] * shafts_[k].getOneU(s, SimTK::MobilizerUIndex(0));
  r.wheelAngle = r.rotorAngle / gearRatio_;
  r.wheelSpeed = r.rotorSpeed / gearRatio_;
  return r;
}

ImuReading VehicleSensors::imu(const SimTK::State& s) const {
  const SimTK::Rotation& R_GC = chassis_.getBodyRotation(s);
  const SimTK::Vec3 angles = R_GC.convertThreeAxesRotationToThreeAngles(
      SimTK::BodyRotationSequence, SimTK::YAxis, SimTK::ZAxis, SimTK::XAxis);
  const SimTK::Vec3 w_C = ~R_GC * chassis_.getBodyAngularVelocity(s);
  ImuReading r;
  r.yaw = angles[0];
  r.pitch = -angles[1];
  r.roll = angles[2];
  r.rollRate = w_C[0];
  r.yawRate = w_C[1];
  r.pitchRate = -w_C[2];
  return r;
}

AccelerometerReading VehicleSensors::accelerometer(const SimTK::State& s) const {
  // The heading: the chassis' forward axis (x) in the ground's horizontal plane (ground y is up).
  SimTK::Vec3 forward = chassis_.getBodyRotation(s).x().asVec3();
  forward[1] = 0;
  const double n = forward.norm();
  const SimTK::Vec3 v = chassis_.getBodyOriginVelocity(s);
  AccelerometerReading r;
  if (n > 0) r.velocity = dot(v, forward) / n;
  r.verticalVelocity = v[1];
  return r;
}

}  // namespace ridersim::vehicle
