#include "vehicle/vehicle_loader.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "core/units.h"
#include "core/yaml_reader.h"
#include "vehicle/chassis_mass_properties.h"

namespace ridersim::vehicle {

namespace {

using yaml::Node;
using yaml::Range;

MotorSpec readMotor(const Node& n) {
  n.onlyKeys({"rated_power_W", "rated_torque_Nm", "rated_speed_rpm", "peak_torque_Nm",
              "rotor_inertia_kgm2", "rotor_mass_kg", "speed_limit_taper_rpm"});
  MotorSpec m;
  m.ratedPower = n.number("rated_power_W", Range::closed(10, 1e5));
  m.ratedTorque = n.number("rated_torque_Nm", Range::closed(0.01, 1000));
  m.ratedSpeed = n.number("rated_speed_rpm", Range::closed(10, 1e5), units::kRpm);
  m.peakTorque = n.number("peak_torque_Nm", Range::closed(0.01, 5000));
  m.rotorInertia = n.number("rotor_inertia_kgm2", Range::closed(0, 1));
  m.rotorMass = n.number("rotor_mass_kg", Range::closed(0, 50));
  if (m.rotorInertia > 0 && m.rotorMass == 0)
    n.errorAt("rotor_mass_kg", "a rotor with inertia needs a mass > 0");
  m.speedLimitTaper = n.number("speed_limit_taper_rpm", Range::closed(1, 1e5), units::kRpm);
  if (m.speedLimitTaper > m.ratedSpeed)
    n.errorAt("speed_limit_taper_rpm",
              fmt::format("the taper band ({:g} rpm) must not exceed the rated speed ({:g} rpm)",
                          m.speedLimitTaper / units::kRpm, m.ratedSpeed / units::kRpm));
  if (m.peakTorque < m.ratedTorque)
    n.warningAt("peak_torque_Nm", fmt::format("peak torque {:g} N·m is below the rated torque {:g} N·m",
                                              m.peakTorque, m.ratedTorque));
  return m;
}

TransmissionSpec readTransmission(const Node& n) {
  n.onlyKeys({"gearbox_ratio", "belt_ratio"});
  TransmissionSpec t;
  t.gearboxRatio = n.number("gearbox_ratio", Range::closed(0.1, 1000));
  t.beltRatio = n.number("belt_ratio", Range::closed(0.1, 100));
  return t;
}

WheelSpec readWheel(const Node& n) {
  n.onlyKeys({"mass_kg", "spin_inertia_kgm2", "diameter_inertia_kgm2", "radius_m", "width_m"});
  WheelSpec w;
  w.mass = n.number("mass_kg", Range::closed(0.1, 100));
  w.spinInertia = n.number("spin_inertia_kgm2", Range::closed(1e-4, 50));
  w.diameterInertia = n.number("diameter_inertia_kgm2", Range::closed(1e-4, 50));
  w.radius = n.number("radius_m", Range::closed(0.02, 1.5));
  w.width = n.number("width_m", Range::closed(0.005, 0.5));
  // A body's inertia must satisfy the triangle inequality: J_spin <= 2·J_diameter.
  if (std::isfinite(w.spinInertia) && std::isfinite(w.diameterInertia) &&
      w.spinInertia > 2 * w.diameterInertia * (1 + 1e-12))
    n.errorAt("diameter_inertia_kgm2",
              fmt::format("a wheel needs at least half its spin inertia about a diameter "
                          "(>= {:g} kg·m²), found {:g}",
                          w.spinInertia / 2, w.diameterInertia));
  return w;
}

LumpedBodySpec readLumped(const Node& n) {
  n.onlyKeys({"mass_kg", "inertia_kgm2", "com_above_axle_m"});
  LumpedBodySpec b;
  b.mass = n.number("mass_kg", Range::closed(1, 2000));
  b.inertia = n.number("inertia_kgm2", Range::closed(0.01, 5000));
  b.comAboveAxle = n.number("com_above_axle_m", Range::closed(0.01, 3));
  return b;
}

DriverLumpSpec readDriverLump(const Node& n) {
  n.onlyKeys({"mass_kg", "inertia_kgm2", "com_above_axle_m", "roll_inertia_kgm2",
              "yaw_inertia_kgm2"});
  DriverLumpSpec d;
  d.mass = n.number("mass_kg", Range::closed(1, 500));
  d.inertia = n.number("inertia_kgm2", Range::closed(0.01, 500));
  d.comAboveAxle = n.number("com_above_axle_m", Range::closed(-1, 3));
  d.rollInertia = n.number("roll_inertia_kgm2", Range::closed(0.01, 500));
  d.yawInertia = n.number("yaw_inertia_kgm2", Range::closed(0.01, 500));
  // Principal moments of a body satisfy the triangle inequality (each <= the sum of the others).
  const double moments[3] = {d.rollInertia, d.yawInertia, d.inertia};
  const char* keys[3] = {"roll_inertia_kgm2", "yaw_inertia_kgm2", "inertia_kgm2"};
  const double sum = moments[0] + moments[1] + moments[2];
  for (int k = 0; k < 3; ++k)
    if (std::isfinite(sum) && moments[k] > (sum - moments[k]) * (1 + 1e-12))
      n.errorAt(keys[k], fmt::format("{:g} kg·m² exceeds the sum of the other two principal moments "
                                     "({:g} kg·m²): no rigid body has such an inertia",
                                     moments[k], sum - moments[k]));
  return d;
}

SensorSpec readSensors(const Node& n) {
  n.onlyKeys({"encoder_counts_per_rev"});
  SensorSpec s;
  // Checked as a whole number in range before it is narrowed to int: 2^32 + 1 is an error, not 1.
  s.encoderCountsPerRev = static_cast<int>(n.integer("encoder_counts_per_rev", Range::closed(0, 1e7)));
  return s;
}

/// The adjustable stem: the range of grip heights, which must hold the nominal one.
void readStem(const Node& bar, VehicleGeometry& g) {
  g.gripAboveAxleMin = g.gripAboveAxleMax = g.gripAboveAxle;
  const std::optional<Node> stem = bar.optionalChild("stem");
  if (!stem) return;
  stem->onlyKeys({"min_grip_above_axle_m", "max_grip_above_axle_m"});
  // Grips above the standing surface.
  const Range above = (std::isfinite(g.platformTopAboveAxle) ? Range::greaterThan(g.platformTopAboveAxle)
                                                             : Range::positive()).atMost(3);
  g.gripAboveAxleMin = stem->number("min_grip_above_axle_m", above);
  g.gripAboveAxleMax = stem->number("max_grip_above_axle_m", above);
  if (!std::isfinite(g.gripAboveAxleMin) || !std::isfinite(g.gripAboveAxleMax)) return;
  if (g.gripAboveAxleMin > g.gripAboveAxleMax)
    stem->errorAt("max_grip_above_axle_m", fmt::format("must be at least min_grip_above_axle_m ({:g} m), "
                                                       "found {:g} m",
                                                       g.gripAboveAxleMin, g.gripAboveAxleMax));
  else if (std::isfinite(g.gripAboveAxle) &&
           (g.gripAboveAxle < g.gripAboveAxleMin || g.gripAboveAxle > g.gripAboveAxleMax))
    bar.errorAt("grip_above_axle_m", fmt::format("{:g} m lies outside the stem range {:g}-{:g} m",
                                                 g.gripAboveAxle, g.gripAboveAxleMin, g.gripAboveAxleMax));
}

VehicleGeometry readGeometry(const Node& n) {
  n.onlyKeys({"track_width_m", "platform", "base", "handlebar", "imu_above_axle_m"});
  VehicleGeometry g;
  g.trackWidth = n.number("track_width_m", Range::closed(0.1, 3));
  g.imuAboveAxle = n.number("imu_above_axle_m", Range::closed(0.01, 3));

  const Node platform = n.child("platform");
  platform.onlyKeys({"top_above_axle_m", "length_m", "width_m", "thickness_m"});
  g.platformTopAboveAxle = platform.number("top_above_axle_m", Range::closed(-0.5, 1));
  g.platformLength = platform.number("length_m", Range::closed(0.1, 2));
  g.platformWidth = platform.number("width_m", Range::closed(0.05, 3));
  g.platformThickness = platform.number("thickness_m", Range::closed(0.001, 0.3));

  const Node base = n.child("base");
  base.onlyKeys({"length_m", "height_m", "width_m"});
  g.baseLength = base.number("length_m", Range::closed(0.01, 3));
  g.baseHeight = base.number("height_m", Range::closed(0.01, 2));
  g.baseWidth = base.number("width_m", Range::closed(0.01, 3));

  const Node bar = n.child("handlebar");
  bar.onlyKeys({"grip_forward_of_axle_m", "grip_above_axle_m", "grip_half_spacing_m",
                "column_diameter_m", "stem"});
  g.gripForward = bar.number("grip_forward_of_axle_m", Range::closed(-1, 1.5));
  g.gripAboveAxle = bar.number("grip_above_axle_m", Range::closed(0.1, 3));
  g.gripHalfSpacing = bar.number("grip_half_spacing_m", Range::closed(0.05, 1));
  g.columnDiameter = bar.number("column_diameter_m", Range::closed(0.005, 0.3));
  readStem(bar, g);

  if (std::isfinite(g.platformWidth) && std::isfinite(g.trackWidth) &&
      g.platformWidth >= g.trackWidth)
    platform.errorAt("width_m", fmt::format("the platform ({:g} m) must fit between the wheels "
                                            "(track width {:g} m)",
                                            g.platformWidth, g.trackWidth));
  return g;
}

/// The paper's vertical spring (eqs. 3-5), the same in every tire set, and how it meets a ground
/// whose overlap with the wheel falls apart (joined: one envelope; separate: a rigid wheel's contacts).
void readVerticalSpring(const Node& n, TireSpec& t) {
  t.contactParts = n.choiceOr<ContactParts>("contact_parts", ContactParts::Joined);
  t.verticalExponent = n.number("vertical_exponent", Range::closed(0.5, 3));
  // F = k·d^theta with k per mm^theta becomes k·1000^theta per m^theta.
  const double kPerMm = n.number("vertical_stiffness_N_per_mm", Range::closed(1, 1e5));
  t.verticalStiffness = kPerMm * std::pow(1.0 / units::kMillimetre, t.verticalExponent);
  t.verticalDamping =
      n.number("vertical_damping_Ns_per_mm", Range::closed(0, 1000), units::kNewtonSecondPerMm);
}

/// The paper's rolling resistance (eq. 7) and the speed its direction fades in over.
void readRollingResistance(const Node& n, TireSpec& t) {
  t.rollingResistance = n.number("rolling_resistance", Range::closed(0, 0.5));
  t.standstillSpeed = n.number("standstill_speed_mm_per_s", Range::closed(0.1, 1e4), units::kMillimetre);
  t.rollingStandstillSpeed = n.numberOr("rolling_standstill_speed_mm_per_s", t.standstillSpeed,
                                        Range::closed(0.1, 1e4), units::kMillimetre);
}

void warnOfRollingResistance(const Node& n, const TireSpec& t) {
  if (t.rollingResistance > 0.1)
    n.warningAt("rolling_resistance",
                fmt::format("{:g} is far above a road tire's 0.005-0.03", t.rollingResistance));
}

/// A brush tire (tire_brush.h): slip and cornering stiffness per load, relaxation lengths, damping.
TireSpec readBrushTire(const Node& n, const std::string& name) {
  n.onlyKeys({"model", "vertical_stiffness_N_per_mm", "vertical_exponent", "vertical_damping_Ns_per_mm",
              "contact_parts", "mu_static", "rolling_resistance", "standstill_speed_mm_per_s",
              "rolling_standstill_speed_mm_per_s", "slip_stiffness_per_load",
              "cornering_stiffness_per_load_per_rad", "longitudinal_relaxation_length_mm",
              "lateral_relaxation_length_mm", "contact_damping_per_load_s_per_m"});
  TireSpec t;
  t.name = name;
  t.model = TireModel::Brush;
  readVerticalSpring(n, t);
  t.muStatic = n.number("mu_static", Range::closed(0.01, 3));
  t.muDynamic = t.muStatic;  // the brush slides at the friction it adheres with (Pacejka, section 3.2)
  t.slipStiffnessPerLoad = n.number("slip_stiffness_per_load", Range::closed(0.5, 1000));
  t.corneringStiffnessPerLoad = n.number("cornering_stiffness_per_load_per_rad", Range::closed(0.5, 1000));
  t.longitudinalRelaxation =
      n.number("longitudinal_relaxation_length_mm", Range::closed(1, 2000), units::kMillimetre);
  t.lateralRelaxation = n.number("lateral_relaxation_length_mm", Range::closed(1, 2000), units::kMillimetre);
  t.contactDampingPerLoad = n.number("contact_damping_per_load_s_per_m", Range::closed(0, 1000));
  readRollingResistance(n, t);
  warnOfRollingResistance(n, t);
  return t;
}

TireSpec readTire(const Node& n, const std::string& name) {
  if (n.choiceOr<TireModel>("model", TireModel::PaperFriction) == TireModel::Brush) return readBrushTire(n, name);
  n.onlyKeys({"model", "vertical_stiffness_N_per_mm", "vertical_exponent", "vertical_damping_Ns_per_mm",
              "contact_parts", "lateral_stiffness_N_per_mm", "cornering_coefficient_N_per_deg", "mu_static",
              "mu_dynamic", "v_mu_static_mm_per_s", "v_mu_dynamic_mm_per_s", "rolling_resistance",
              "standstill_speed_mm_per_s", "rolling_standstill_speed_mm_per_s"});
  TireSpec t;
  t.name = name;
  readVerticalSpring(n, t);
  t.lateralStiffness =
      n.number("lateral_stiffness_N_per_mm", Range::closed(0.1, 1e5), units::kNewtonPerMm);
  t.corneringCoefficient =
      n.number("cornering_coefficient_N_per_deg", Range::closed(0.1, 1e5), 1.0 / units::kDegree);
  t.muStatic = n.number("mu_static", Range::closed(0.01, 3));
  t.muDynamic = n.number("mu_dynamic", Range::closed(0.01, 3));
  t.vMuStatic = n.number("v_mu_static_mm_per_s", Range::closed(0.1, 1e5), units::kMillimetre);
  t.vMuDynamic = n.number("v_mu_dynamic_mm_per_s", Range::closed(0.1, 1e5), units::kMillimetre);
  readRollingResistance(n, t);

  if (t.vMuDynamic <= t.vMuStatic)
    n.errorAt("v_mu_dynamic_mm_per_s",
              fmt::format("must be greater than v_mu_static_mm_per_s ({:g} mm/s), found {:g} mm/s",
                          t.vMuStatic / units::kMillimetre, t.vMuDynamic / units::kMillimetre));
  if (t.muDynamic > t.muStatic)
    n.warningAt("mu_dynamic", fmt::format("dynamic friction {:g} exceeds static friction {:g}: "
                                          "unusual, but the model accepts it",
                                          t.muDynamic, t.muStatic));
  warnOfRollingResistance(n, t);
  return t;
}

void readTires(const Node& n, VehicleSpec& spec) {
  n.onlyKeys({"default", "sets"});
  const Node sets = n.child("sets");
  if (sets.valid() && (!sets.isMap() || sets.size() == 0))
    sets.error("expected a map of named tire sets with at least one entry");
  for (const std::string& name : sets.keys()) spec.tireSets.push_back(readTire(sets.child(name), name));

  spec.defaultTireSet = n.text("default");
  const bool known = std::any_of(spec.tireSets.begin(), spec.tireSets.end(),
                                 [&](const TireSpec& t) { return t.name == spec.defaultTireSet; });
  if (!spec.defaultTireSet.empty() && !known) {
    std::vector<std::string> names;
    for (const TireSpec& t : spec.tireSets) names.push_back(t.name);
    const std::string close = yaml::closestMatch(spec.defaultTireSet, names);
    n.errorAt("default", fmt::format("no tire set named '{}' under tires.sets{}", spec.defaultTireSet,
                                     close.empty() ? "" : "; did you mean '" + close + "'?"));
  }
}

void checkConsistency(const Node& root, const VehicleSpec& spec) {
  const double chassisMass = spec.lumped.mass - spec.driverLump.mass;
  if (std::isfinite(chassisMass) && chassisMass <= 0)
    root.errorAt("driver_lumped", fmt::format("the driver ({:g} kg) must weigh less than the lumped "
                                              "chassis + driver mass lumped.mass_kg ({:g} kg)",
                                              spec.driverLump.mass, spec.lumped.mass));
  else if (std::isfinite(chassisMass)) {
    // What remains of J for the chassis (chassis_mass_properties.h) must be a positive inertia.
    const ChassisMassProperties chassis = deriveChassisMassProperties(spec);
    if (std::isfinite(chassis.pitchInertia) && chassis.pitchInertia <= 0)
      root.child("lumped").errorAt(
          "inertia_kgm2",
          fmt::format("J = {:g} kg·m² leaves the chassis a pitch inertia of {:g} kg·m² about its COM "
                      "once the driver (J_D, M_D at {:g} m) is taken out; it must be > 0",
                      spec.lumped.inertia, chassis.pitchInertia, spec.driverLump.comAboveAxle));
    else if (std::isfinite(chassis.pitchInertia) &&
             (2 * spec.motor.rotorMass >= chassis.mass || 2 * spec.motor.rotorInertia >= chassis.pitchInertia))
      root.child("motor").errorAt(
          "rotor_mass_kg",
          fmt::format("two rotors ({:g} kg, {:g} kg·m² each) must be lighter than the chassis they are "
                      "part of ({:g} kg, pitch inertia {:g} kg·m²)",
                      spec.motor.rotorMass, spec.motor.rotorInertia, chassis.mass, chassis.pitchInertia));
  }
}

LoadedVehicle readVehicle(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"name", "gravity_m_per_s2", "motor", "transmission", "wheel", "lumped",
                 "driver_lumped", "geometry", "sensors", "tires"});
  LoadedVehicle out;
  VehicleSpec& spec = out.spec;
  spec.sourceFile = doc.file();
  spec.name = root.text("name");
  spec.gravity = root.number("gravity_m_per_s2", Range::closed(0.1, 30));
  spec.motor = readMotor(root.child("motor"));
  spec.transmission = readTransmission(root.child("transmission"));
  spec.wheel = readWheel(root.child("wheel"));
  spec.lumped = readLumped(root.child("lumped"));
  spec.driverLump = readDriverLump(root.child("driver_lumped"));
  spec.geometry = readGeometry(root.child("geometry"));
  spec.sensors = readSensors(root.child("sensors"));
  readTires(root.child("tires"), spec);
  checkConsistency(root, spec);
  out.warnings = doc.finish();
  return out;
}

}  // namespace

const TireSpec& VehicleSpec::tireSet(const std::string& setName) const {
  for (const TireSpec& t : tireSets)
    if (t.name == setName) return t;
  std::string known;
  for (const TireSpec& t : tireSets) known += (known.empty() ? "" : ", ") + t.name;
  throw InputError("tires", fmt::format("no tire set named '{}' in {} (known: {})", setName,
                                        sourceFile, known));
}

LoadedVehicle loadVehicleSpec(const std::string& file) {
  return yaml::readFile(file, readVehicle);
}

LoadedVehicle parseVehicleSpec(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readVehicle);
}

}  // namespace ridersim::vehicle
