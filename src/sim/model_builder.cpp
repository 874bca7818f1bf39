#include "sim/model_builder.h"

#include <cmath>

#include <fmt/format.h>

#include "anthropometry/scaling.h"
#include "ground/ground_loader.h"
#include "model/handlebar_stem.h"
#include "model/rigid_driver.h"
#include "model/segmented_driver.h"
#include "motion/motion_loader.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::sim {

namespace {

/// `e` with its errors that name no file located in the scenario: a subject that cannot reach the grips
/// (in this posture, on this vehicle) at the subject's height, others at their key.
InputError locatedInScenario(const InputError& e, const scenario::Scenario& scenario) {
  std::vector<Diagnostic> located = e.diagnostics();
  for (Diagnostic& d : located)
    if (d.file.empty()) {
      const bool reach = d.key == "grips" || d.key == "handlebar";
      d = scenario.placeOf(reach ? "subject.height_m" : d.key, d.message);
    }
  return InputError(located);
}

/// The scenario's ground (null: flat), also copied to `spec`. A step or pothole at least as high as the
/// wheel radius would meet the tire on its face, which the contact model does not cover.
std::shared_ptr<const ground::GroundProfile> loadGroundFor(const scenario::Scenario& scenario, const vehicle::VehicleSpec& vehicle,
                                                           ground::GroundSpec& spec) {
  if (scenario.groundFile.empty()) return nullptr;
  spec = ground::loadGround(scenario.groundFile);
  for (const ground::HeightFeature& f : spec.features)
    if (f.shape != ground::HeightFeature::Shape::Bump && std::abs(f.height) >= 0.5 * vehicle.wheel.radius)
      throw InputError({scenario.placeOf(
          "ground", fmt::format("the ground '{}' has a step of {} m; the tire model covers steps up to half the "
                                "wheel radius ({} m for this vehicle), which the wheel meets below its axle",
                                scenario.groundFile, std::abs(f.height), 0.5 * vehicle.wheel.radius))});
  return std::make_shared<const ground::GroundProfile>(spec);
}

}  // namespace

BuiltModel buildModel(const scenario::Scenario& scenario) {
  BuiltModel m;
  vehicle::LoadedVehicle loaded = vehicle::loadVehicleSpec(scenario.vehicle.file);
  m.vehicle = loaded.spec;
  m.warnings = loaded.warnings;
  m.tireSet = scenario.vehicle.tireSet.empty() ? m.vehicle.defaultTireSet : scenario.vehicle.tireSet;
  try {
    m.vehicle.tireSet(m.tireSet);
  } catch (const InputError& e) {
    // The vehicle file is fine; the scenario's choice is not.
    Diagnostic d = e.diagnostics().front();
    d.file = scenario.sourceFile;
    d.key = "vehicle.tire_set";
    throw InputError({d});
  }
  if (scenario.controller.encoderCountsPerRev)
    m.vehicle.sensors.encoderCountsPerRev = *scenario.controller.encoderCountsPerRev;

  const anthropometry::Subject& subject = scenario.subject;
  anthropometry::checkSubject(subject, "subject.height_m", "subject.mass_kg");
  try {
    m.segments = anthropometry::scale(subject);
  } catch (const InputError& e) {
    // Errors about the subject itself (e.g. "sex": a table without data for that sex) are the
    // scenario's; those about a table file keep that file.
    std::vector<Diagnostic> located = e.diagnostics();
    for (Diagnostic& d : located)
      if (d.file.empty()) {
        d.file = scenario.sourceFile;
        d.key = "subject." + d.key;
      }
    throw InputError(located);
  }
  m.warnings.insert(m.warnings.end(), m.segments.warnings.begin(), m.segments.warnings.end());
  const driver::DriverPosture postureFile = driver::loadDriverPosture(scenario.driver.postureFile);
  // The stem is set for this subject and posture before the vehicle is built, so the grips, the
  // handlebar drawing and the driver's hands agree.
  try {
    m.vehicle.geometry.gripAboveAxle = model::fitHandlebar(m.vehicle.geometry, m.segments, postureFile).gripAboveAxle;
  } catch (const InputError& e) {
    throw locatedInScenario(e, scenario);
  }

  model::RigOptions options;
  options.vehicle.ground = loadGroundFor(scenario, m.vehicle, m.ground);
  options.vehicle.tireSet = m.tireSet;
  options.lumpedDriver = false;
  options.vehicle.gear = scenario.simulation.gear;
  m.rig = std::make_unique<model::Rig>(m.vehicle, options);
  try {
    // The posture's ankle solved so that the subject stands with its COM over its feet.
    driver::DriverPosture posture = model::balancedPosture(*m.rig, m.segments, postureFile);
    if (scenario.driver.model == model::DriverKind::Rigid) {
      m.driver = std::make_unique<model::RigidDriver>(model::addRigidDriver(*m.rig, m.segments, posture));
    } else {
      const motion::MotionProfile motion = motion::loadMotionProfile(scenario.driver.motionFile);
      const scenario::DriverSpec& d = scenario.driver;
      interface::DriverInterfaceSpec contact = interface::loadDriverInterface(d.interfaceFile);
      if (d.handLoadDown) contact.standingHandLoadDown = *d.handLoadDown;
      if (d.handLoadForward) contact.standingHandLoadForward = *d.handLoadForward;
      contact.grip.stiffness *= d.stiffnessScale;
      contact.grip.torsionalStiffness *= d.stiffnessScale;
      contact.grip.damping *= d.dampingScale;
      contact.grip.torsionalDamping *= d.dampingScale;
      // The joints file's values are for its reference adult: this subject's come from its own build.
      const driver::PassiveJointParameters file = driver::loadPassiveJoints(d.jointsFile);
      const double mass = m.segments.subject.mass, height = m.segments.subject.height;
      const driver::PassiveJointParameters joints =
          file.forSubject(mass, height).scaled(d.stiffnessScale, d.dampingScale);
      m.jointStiffnessFactor = file.stiffnessFactorFor(mass, height) * d.stiffnessScale;
      auto segmented = std::make_unique<model::SegmentedDriver>(*m.rig, m.segments, posture, joints, contact, motion, d.stepOff);
      m.disturbances = model::addDisturbances(*m.rig, &segmented->model(), m.segments, scenario.disturbances);
      m.driver = std::move(segmented);
    }
    if (scenario.driver.model == model::DriverKind::Rigid)
      m.disturbances = model::addDisturbances(*m.rig, nullptr, m.segments, scenario.disturbances);
  } catch (const InputError& e) {
    throw locatedInScenario(e, scenario);
  }
  return m;
}

}  // namespace ridersim::sim
