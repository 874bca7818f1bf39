#include "sim/run_stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "control/pitch_limit_shutdown.h"
#include "control/rider_detection.h"
#include "control/speed_limiter.h"
#include "control/torque_headroom.h"
#include "control/vehicle_fault.h"
#include "model/body_names.h"
#include "model/disturbance_schedule.h"
#include "render/camera.h"
#include "sim/disturbance_monitor.h"
#include "sim/grade_monitor.h"
#include "sim/homologation_monitor.h"
#include "sim/ground_monitor.h"
#include "sim/interface_monitor.h"
#include "sim/stop_monitor.h"
#include "sim/safety_monitor.h"
#include "sim/start_clearance.h"

namespace ridersim::sim {

namespace {

/// Rate [1/s] of the stiffest mode an explicit step must resolve: a wheel slipping on the steep
/// start of the friction curve (slope 1.5·mu_s/v_mus at zero slip for the cubic STEP of the tire
/// law; a brush tire's contact damping), with the rolling resistance's viscous part at standstill
/// added, against its own spin inertia and the rotor's seen through the gear, at `loadFactor` times
/// the static load; for a brush tire also the frequency of the wheel's spin on its spring.
double wheelSlipRate(const model::Rig& rig, const SimTK::State& s, double loadFactor) {
  const vehicle::VehicleModel& v = rig.vehicle();
  const vehicle::TireLaw& law = v.tireLaw();
  double rate = 0;
  for (Side side : kBothSides) {
    const vehicle::TireContact c = v.tire(side).contact(s);
    const double Re = v.spec().wheel.radius - c.deflection, n = v.gearRatio();
    const double spinInertia = v.spec().wheel.spinInertia + n * n * v.spec().motor.rotorInertia;
    const double load = loadFactor * c.normalForce;
    const double standingDamping = law.spinDamping(load, Re) + law.rollingDamping(load, Re);
    const double spinFrequency = std::sqrt(law.standstillStiffness(load) * Re * Re / spinInertia);
    rate = std::max({rate, standingDamping / spinInertia, spinFrequency});
  }
  return rate;
}

/// h·lambda at which a fixed-step method stops damping a decaying mode lambda (negative real axis).
double stabilityLimit(model::IntegratorKind kind) {
  switch (kind) {
    case model::IntegratorKind::RungeKutta2: return 2.0;
    case model::IntegratorKind::SemiExplicitEuler2: return 4.0;
    default: return 2.51;
  }
}

/// The stiff rates an explicit step must resolve [1/s].
struct StiffRates {
  double wheelSlip = 0;      ///< the tires' slip mode at the wheel load sized for (wheelSlipRate)
  double driverDamping = 0;  ///< a damper of the driver on its lightest segment
};

/// The integrator of the scenario. An automatic step is the controller period divided by the
/// smallest whole number that keeps h·lambda within a share of the method's stability limit on the
/// negative real axis (RK2: 2.0, RK3: 2.51, SE2: 4.0, as its result is two semi-explicit Euler half
/// steps, each stable to h/2·lambda = 2): 75 % for the driver's dampers, 60 % for the wheels' slip.
/// The slip rate grows with the wheel load, and the rate is taken at the static load (on a ground with
/// a sharp edge at simulation.impact_load_factor times it, an impact's peak): D's crouch
/// raises the load by 30 %, and with 75 % the 120-130 kg riders (h·lambda = 2.68 and 2.86 static at
/// 1 ms) rang on the slip mode at the crouch's peak (friction use 0.14 at 110 kg, 0.68 at 120 kg; the
/// driver pushed on the platform with up to 340 N that no motion of its own accounted for), while
/// 110 kg (2.50) did not; 60 % (2.4) halves their step and leaves the 70 kg riders' (1.8) and the
/// 100 kg riders' (2.33) as they were. (Those figures are the slip's damping alone; with the rolling
/// resistance's at standstill, 4.6 % more at its 20 mm/s, 70 kg reads 1.87 and 100 kg 2.43, which
/// halves the step from about 99 kg up.)
model::IntegratorSettings integratorFor(const scenario::SimulationSpec& sim, double controllerPeriod,
                                        const StiffRates& rates) {
  model::IntegratorSettings s;
  s.kind = sim.integrator;
  s.accuracy = sim.accuracy;
  if (s.kind == model::IntegratorKind::RungeKuttaMerson) {
    s.fixedStep = 0.0;
  } else if (sim.step > 0) {
    s.fixedStep = sim.step;
  } else {
    const double limit = stabilityLimit(s.kind);
    const double divisions = std::max({1.0, std::ceil(controllerPeriod * rates.wheelSlip / (0.6 * limit)),
                                       std::ceil(controllerPeriod * rates.driverDamping / (0.75 * limit))});
    s.fixedStep = controllerPeriod / divisions;
  }
  return s;
}

/// The set-point the controller follows: the paper's law takes an external profile exactly as given,
/// the product controller its S-curve (control/profile_s_curve.h) with its braking paced
/// (control/paced_braking.h).
control::SpeedSetpoint speedSetpointFor(const scenario::SetpointSpec& s, const control::BalanceControllerSettings& c) {
  if (s.driverAssigned) return control::SpeedSetpoint::driverLean(s.lean);
  if (c.kind == control::ControllerKind::Product)
    return control::SpeedSetpoint::externalSCurve(s.speed, c.product.profileJerk, c.product.brakingPace);
  return control::SpeedSetpoint::external(s.speed);
}

/// The rider's gains, and with `riderless` (a rider who steps off) the vehicle alone's, on the same poles
/// `riderlessPoleScale` times faster (the product law's vehicle alone tracks its planned stop,
/// control/riderless_stop.h; the paper's law keeps the rider's poles: 1).
GainChoice chooseGains(const scenario::Scenario& sc, const control::PlanarParameters& planar,
                       const std::optional<control::PlanarParameters>& riderless, double riderlessPoleScale) {
  GainChoice g;
  try {
    g.design = control::designController(planar, sc.controller.poles, "controller.poles");
    if (riderless) {
      std::vector<control::Pole> poles = sc.controller.poles;
      for (control::Pole& pole : poles) pole *= riderlessPoleScale;
      g.riderless = control::designController(*riderless, poles, "controller.poles");
    }
  } catch (const InputError& e) {
    // Located where it comes from: the poles asked for, or the vehicle (and driver) whose model
    // cannot be controlled or meet the default poles.
    std::vector<Diagnostic> located;
    for (const Diagnostic& d : e.diagnostics())
      located.push_back(
          sc.placeOf(d.key == "controller.poles" && sc.places.count("controller.poles") ? "controller.poles" : "vehicle.file",
                     d.message));
    throw InputError(located);
  }
  for (int i = 0; i < 4; ++i) g.designed[i] = g.design.gains(i);
  g.source = sc.controller.gains ? GainSource::Scenario : GainSource::Design;
  g.used = sc.controller.gains ? *sc.controller.gains : g.designed;
  return g;
}

double averageDeflection(const model::Rig& rig, const SimTK::State& s) {
  double d = 0;
  for (Side side : kBothSides) d += 0.5 * rig.vehicle().tire(side).contact(s).deflection;
  return d;
}

/// The controller's settings as the scenario gives them, with what the run's start fixes: the gains,
/// the rolling radius, each wheel's static load and spin inertia (the wheel with its rotor through
/// the gear), the yaw inertia, track width and peak wheel torque; the braking and the hold at rest are
/// the safety section's.
control::BalanceControllerSettings controllerSettingsFor(const scenario::Scenario& sc, const GainChoice& gains,
                                                         double rollingRadius, const vehicle::VehicleSpec& vehicle,
                                                         double totalMass, double yawInertia) {
  control::BalanceControllerSettings cs = sc.controller.balance;
  cs.staticWheelLoad = 0.5 * totalMass * vehicle.gravity;
  const double N = vehicle.transmission.totalRatio();
  cs.wheelSpinInertia = vehicle.wheel.spinInertia + N * N * vehicle.motor.rotorInertia;
  cs.yawInertia = yawInertia;
  cs.trackWidth = vehicle.geometry.trackWidth;
  cs.maxWheelTorque = vehicle.motor.peakTorque * N;
  cs.gains = gains.used;
  if (gains.riderless)
    cs.riderlessGains = std::array<double, 4>{gains.riderless->gains(0), gains.riderless->gains(1),
                                              gains.riderless->gains(2), gains.riderless->gains(3)};
  cs.rollingRadius = rollingRadius;
  static_cast<control::BrakingSettings&>(cs) = sc.safety;
  cs.controlledShutdownHold = sc.safety.fault.holdAtRest;
  return cs;
}

/// Registers `monitor` with the run's system (which owns it) and in the run's list of monitors, whose
/// results the summary composes: one line per monitor, in the order Simbody calls them.
template <class Monitor>
void addMonitor(PreparedRun& run, Monitor* monitor) {
  run.model.rig->system().addEventHandler(monitor);
  run.monitors.push_back(monitor);
}

/// The panic detectors' thresholds from the scenario, measured from `staticForce`.
control::PanicDetectorSettings panicSettingsFor(const scenario::SafetySpec& s, double staticForce) {
  control::PanicDetectorSettings p = s;
  p.staticForce = staticForce;
  return p;
}

/// The safety modes (control/safety_mode.h), after the controller: each reads the sample's state and
/// acts from the controller's next sample. The panic detectors record in every run; with the safety
/// disabled none of them acts.
void addSafetyModes(PreparedRun& run) {
  const scenario::Scenario& sc = run.scenario;
  model::Rig& rig = *run.model.rig;
  SimTK::MultibodySystem& system = rig.system();
  const double period = run.controllerSettings.period();
  control::SafetySettings ss;
  ss.panic = panicSettingsFor(sc.safety, run.staticPlatformForce);
  ss.acting = sc.safety.enabled ? sc.safety.detectors : std::vector<control::PanicDetectorKind>{};
  ss.pitchLimit = sc.safety.enabled ? std::optional<double>(sc.safety.pitchLimit) : std::nullopt;
  if (run.controllerSettings.kind == control::ControllerKind::Product) {
    ss.obstacleConfirm = run.controllerSettings.product.obstacleConfirm;
    if (run.controllerSettings.product.detectorBaseCompensation)
      ss.baseAccelerationMass = run.staticPlatformForce / rig.vehicle().spec().gravity;
  }
  const model::AttachedDriver* driver = run.model.driver.get();
  addMonitor(run, new SafetyMonitor(
                      system, *run.memory,
                      [driver](const SimTK::State& s) { return driver->contactForces(s).platformDown(); },
                      rig.vehicle().sensors(), ss, period, run.log));
  if (sc.safety.enabled && sc.safety.pitchShutdown.enabled)
    system.addEventHandler(
        new control::PitchLimitShutdown(*run.memory, rig.vehicle().sensors(), sc.safety.pitchShutdown, period, run.log));
  // The rigid lump has no feet of its own: nothing on the load cells to watch.
  if (sc.safety.enabled && sc.safety.riderDetection.enabled && driver->footSupport().hasSoles()) {
    system.addEventHandler(new control::RiderDetection(
        system, *run.memory,
        [driver](const SimTK::State& s) {
          const model::ContactForces c = driver->contactForces(s);
          return std::array<double, 2>{c.cells[0].normal, c.cells[1].normal};
        },
        sc.safety.riderDetection, period, run.log));
  }
  if (sc.safety.enabled && sc.safety.torqueHeadroom.enabled) {
    control::TorqueHeadroomSettings h = sc.safety.torqueHeadroom;
    const vehicle::VehicleModel& v = rig.vehicle();
    h.peakWheelTorque = 2 * v.gearRatio() * v.spec().motor.peakTorque;
    system.addEventHandler(new control::TorqueHeadroom(*run.memory, h, period, run.log));
  }
  if (sc.safety.enabled && sc.safety.tiltBack.enabled) {
    system.addEventHandler(new control::SpeedLimiter(*run.memory, sc.safety.tiltBack, period, run.log));
  }
  if (sc.safety.enabled && sc.safety.fault.enabled) {
    system.addEventHandler(new control::VehicleFault(*run.memory, sc.safety.fault, period, run.log));
  }
  addMonitor(run, new StopMonitor(rig, *run.memory, period, sc.safety.holdCheckTime,
                                  run.controllerSettings.stopSpeed));
  if (!run.model.inputs.ground.features.empty()) addMonitor(run, new GroundMonitor(rig, run.model.inputs.ground, period));
  // Flat ground has no grade to report, and its runs keep exactly the handlers they had.
  if (!run.model.inputs.ground.flat()) addMonitor(run, new GradeMonitor(rig, period));
  // The wheels' flights on a ground file (wheel_airborne, wheel_landed) and, when the scenario asks for
  // it, the type-approval verdict; flat-ground runs without one keep exactly the handlers they had.
  if (!run.model.inputs.ground.flat() || sc.homologation.judged) {
    const double staticWheelLoad = run.totalMass * rig.vehicle().spec().gravity / 2;
    const std::optional<double> lastFootOff =
        sc.driver.stepOff ? std::optional<double>(sc.driver.stepOff->time + sc.driver.stepOff->secondFootDelay)
                          : std::nullopt;
    addMonitor(run, new HomologationMonitor(rig, *run.memory, sc.homologation, staticWheelLoad, lastFootOff, period,
                                            run.log, run.controllerSettings.stopSpeed));
  }
}

/// The pushes' and gusts' starts and ends (logged), and the monitor of the vehicle's answer, a reader
/// after the controller. Nothing without them: other runs keep their handlers.
void addDisturbanceHandlers(PreparedRun& run) {
  const model::ExternalForces* forces = run.model.disturbances.forces;
  if (!forces) return;
  SimTK::MultibodySystem& system = run.model.rig->system();
  std::shared_ptr<control::EventLog> log = run.log;
  const std::vector<model::ExternalForceSpec> specs = run.scenario.disturbances.forces;
  system.addEventHandler(new model::DisturbanceSchedule(system, *forces, [log, specs](double t, int k, bool started) {
    const model::ExternalForceSpec& f = specs[k];
    const std::string kind(nameOf(f.kind));
    if (started)
      log->add(t, RunEventKind::DisturbanceStart, f.pulse.magnitude,
               fmt::format("{} {} of {:g} N (impulse {:g} N·s) begins", f.key, kind, f.pulse.magnitude,
                           f.pulse.impulse()));
    else
      log->add(t, RunEventKind::DisturbanceEnd, f.pulse.impulse(), fmt::format("{} {} is over", f.key, kind));
  }));
  addMonitor(run, new DisturbanceMonitor(*run.model.rig, *run.memory, *forces, specs, run.controllerSettings.period()));
}

/// The handlers, in the order Simbody calls them at a sample: first those that write the state (the
/// controller's command, the driver's slow postural control), then those that only read it (the
/// safety detector, the watch on the feet, the fault monitor), the recorder last. The readers realize
/// the state to Acceleration with this sample's command, which is the realization the integrator
/// starts its next step from: reading costs nothing. A reader placed before a writer would cost a
/// realization per sample.
void addHandlers(PreparedRun& run) {
  const scenario::Scenario& sc = run.scenario;
  model::Rig& rig = *run.model.rig;
  SimTK::MultibodySystem& system = rig.system();
  const control::BalanceControllerSettings& cs = run.controllerSettings;
  std::shared_ptr<control::EventLog> log = run.log;
  run.controller = new control::BalanceController(rig.vehicle(), *run.memory, cs, speedSetpointFor(sc.setpoint, cs),
                                         sc.setpoint.yawRate, log);
  system.addEventHandler(run.controller);
  run.model.driver->addEventHandlers(system, cs.period(), [log](double t, int side, double load) {
    log->add(t, RunEventKind::GripRelease, load,
             fmt::format("the {} hand lets go of its grip under {:.0f} N", sideName(kBothSides[side]), load));
  });
  run.model.driver->addStepOff(system, [log](double t, const std::string& what) {
    log->add(t, RunEventKind::StepOff, 0, what);
  });
  addSafetyModes(run);
  addDisturbanceHandlers(run);
  if (run.model.driver->footSupport().hasSoles())
    system.addEventHandler(new InterfaceMonitor(system, *run.model.driver, cs.period(), log));
  FaultLimits limits;
  limits.fallPitch = sc.simulation.fallPitch;
  limits.fallRoll = sc.simulation.fallRoll;
  limits.divergedSpeed = sc.simulation.divergedSpeed;
  system.addEventHandler(new FaultMonitor(rig, cs.period(), limits,
                                          run.fault, model::bodyNames(rig, *run.model.driver)));
  run.recorder = new Recorder(rig, *run.model.driver, *run.memory, sc.outputs.rate, run.staticPlatformForce, nullptr);
  const std::optional<scenario::SegmentedDriverInputs>& segmented = run.model.inputs.segmented;
  if (segmented && segmented->muscles) {
    const double bodyWeight = run.model.driver->mass() * rig.vehicle().spec().gravity;
    run.recorder->recordContactForces(
        std::make_unique<JointContactSampler>(rig.matter(), *run.model.driver, *segmented->muscles, bodyWeight));
  }
  if (const model::ExternalForces* forces = run.model.disturbances.forces)
    run.recorder->recordDisturbanceForce([forces](const SimTK::State& s) { return forces->total(s); });
  system.addEventHandler(run.recorder);  // last: see recorder.h
}

}  // namespace

std::unique_ptr<PreparedRun> prepareRun(const scenario::Scenario& sc) {
  const auto start = std::chrono::steady_clock::now();
  render::validateViews(sc.outputs.snapshots.views, "outputs.snapshots.views");
  if (sc.outputs.frames.every > 0) render::validateViews({sc.outputs.frames.view}, "outputs.frames.view");
  auto run = std::make_unique<PreparedRun>();
  run->scenario = sc;
  run->model = buildModel(sc);
  model::Rig& rig = *run->model.rig;
  model::AttachedDriver& driver = *run->model.driver;
  run->memory.emplace(rig.forces(), sc.setpoint.initialSpeed);

  // Design on the linearized model of this driver on this vehicle, in the starting posture.
  SimTK::State designState = rig.restingState(sc.setpoint.initialSpeed);
  checkWheelsClearOfEdges(rig, designState, run->model.inputs.ground);
  driver.prepareInitialState(designState);
  const model::RotorLumping rotors =
      sc.controller.includeRotorInertia ? model::RotorLumping::Reflected : model::RotorLumping::Excluded;
  run->planar = model::lumpPlanarParameters(rig, designState, rotors);
  // A rider who steps off leaves the vehicle alone: its own gains, for after rider_absent, on the
  // vehicle alone lumped as the chosen law uses it. The product law plans its riderless stop on the
  // vehicle as built, the rotors' coupling of chassis and wheels included (a third of the riderless
  // chassis' pitch inertia), and designs its riderless gains on that plant too; the paper's law keeps
  // the lumping of its own design.
  const bool product = sc.controller.balance.kind == control::ControllerKind::Product;
  const std::optional<control::PlanarParameters> riderless =
      sc.driver.stepOff ? std::optional<control::PlanarParameters>(model::lumpPlanarParameters(
                              rig, designState, product ? model::RotorLumping::Coupled : rotors, true))
                        : std::nullopt;
  run->gains = chooseGains(sc, run->planar, riderless,
                           product ? sc.controller.balance.product.riderlessPoleScale : 1.0);
  // The standing platform force the safety detector measures the rise from (no motor torque yet).
  rig.system().realize(designState, SimTK::Stage::Acceleration);
  run->staticPlatformForce = driver.contactForces(designState).platformDown();
  run->totalMass = rig.totalMass(designState);
  // The product's yaw loop is designed on the yaw inertia of everything, rider included, about the
  // vertical (Ground y) through the mass centre, in the starting posture (control/yaw_loop.h).
  const double yawInertia = rig.matter().calcSystemCentralInertiaInGround(designState).getMoments()[1];
  const double rollingRadius = run->model.inputs.vehicle.wheel.radius - averageDeflection(rig, designState);
  // The roll-over cap's limit (control/yaw_loop.h): h the mass centre of everything, wheels included,
  // above the ground under the axle (the rolling radius below it), in the starting posture.
  const SimTK::Vec3 axle = rig.vehicle().chassis().getBodyOriginLocation(designState);
  const double comHeight = rollingRadius + (rig.matter().calcSystemMassCenterLocationInGround(designState) - axle)[1];
  // The stiffest rate an explicit step must resolve: the tires' slip, at an impact's load where the
  // ground has an edge (sharp, or a ramp's kink: on the one-sided drop read as 10 % ramps the static
  // load's 1 ms let 100 kg pass at 2.2 m/s where 0.5, 0.25 and 0.125 ms all fall), or a damper of the
  // driver on its lightest segment (a small subject's hand spinning on its wrist).
  const double sizedLoad = rig.vehicle().ground().hasEdge() ? sc.simulation.impactLoadFactor : 1.0;
  const StiffRates rates{wheelSlipRate(rig, designState, sizedLoad), driver.fastestDampingRate()};
  run->stiffestRate = std::max(rates.wheelSlip, rates.driverDamping);
  // Event handlers change the system's topology: designState is not used past this point.
  run->controllerSettings =
      controllerSettingsFor(sc, run->gains, rollingRadius, run->model.inputs.vehicle, run->totalMass, yawInertia);
  if (product) run->controllerSettings.riderlessPlant = riderless;
  run->controllerSettings.tippingAcceleration = control::tippingAcceleration(
      run->model.inputs.vehicle.geometry.trackWidth, comHeight, run->model.inputs.vehicle.gravity);
  run->integration = integratorFor(sc.simulation, run->controllerSettings.period(), rates);
  addHandlers(*run);
  run->prepareWallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace ridersim::sim
