// Measures integrators and gear constraints on the vehicle with a rigid driver under the paper's 1 kHz
// feedback, 5 s of the ramp to 1.8 m/s: simulated seconds per CPU second (best of 3 runs, CPU time of
// the process, so that other jobs on a shared machine disturb it less), steps, realizations, and the
// largest pitch and speed differences to a tight reference (RKM, accuracy 1e-8). Not a test: run it by
// hand (`model_benchmark`); src/sim/README.md quotes its output.

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "paper_feedback.h"
#include "rig_test_support.h"

namespace {

using namespace ridersim;

struct Run {
  std::vector<double> pitch, forwardSpeed;
  double speed = 0;  ///< simulated s per CPU s
  int steps = 0, realizations = 0;
};

Run simulateOnce(const model::IntegratorSettings& settings, vehicle::GearConstraint gear, bool driver, double duration) {
  model::RigOptions options;
  options.vehicle.gear = gear;
  options.lumpedDriver = driver;
  model::Rig rig(testing::shippedVehicle(), options);
  const vehicle::VehicleModel& v = rig.vehicle();
  if (driver) {
    auto* feedback = new testing::PaperFeedback(v, testing::rampSetpoint(1.0, 1.0, 1.8), 1e-3);
    rig.system().addEventHandler(feedback);
  }
  SimTK::State s = rig.restingState(driver ? 0.0 : 2.0);
  Run run;
  const std::unique_ptr<SimTK::Integrator> integ = model::makeIntegrator(rig.system(), settings);
  SimTK::TimeStepper stepper(rig.system(), *integ);
  const std::clock_t start = std::clock();
  stepper.initialize(s);
  for (int k = 1; k <= static_cast<int>(std::lround(duration / 0.01)); ++k) {
    stepper.stepTo(k * 0.01);
    run.pitch.push_back(v.sensors().imu(stepper.getState()).pitch);
    run.forwardSpeed.push_back(v.chassis().getBodyOriginVelocity(stepper.getState())[0]);
  }
  run.speed = duration / (double(std::clock() - start) / CLOCKS_PER_SEC);
  run.steps = integ->getNumStepsTaken();
  run.realizations = integ->getNumRealizations();
  return run;
}

Run simulate(const model::IntegratorSettings& settings, vehicle::GearConstraint gear, bool driver, double duration) {
  Run best = simulateOnce(settings, gear, driver, duration);
  for (int k = 0; k < 2; ++k) {
    const Run r = simulateOnce(settings, gear, driver, duration);
    if (r.speed > best.speed) best = r;
  }
  return best;
}

double largestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

model::IntegratorSettings settings(model::IntegratorKind kind, double fixedStep, double accuracy) {
  model::IntegratorSettings s;
  s.kind = kind;
  s.fixedStep = fixedStep;
  s.accuracy = accuracy;
  return s;
}

}  // namespace

/// The two gear constraints alone, interleaved (`model_benchmark gear`): best of 5 each.
void compareGears(double duration) {
  const model::IntegratorSettings rk3 = settings(model::IntegratorKind::RungeKutta3, 1e-3, 1e-4);
  double best[2] = {0, 0};
  for (int k = 0; k < 5; ++k) {
    best[0] = std::max(best[0], simulateOnce(rk3, vehicle::GearConstraint::CoordinateCoupler, true, duration).speed);
    best[1] = std::max(best[1], simulateOnce(rk3, vehicle::GearConstraint::SpeedCoupler, true, duration).speed);
  }
  std::printf("RK3 fixed 1 ms, sim-s/cpu-s, best of 5 interleaved: CoordinateCoupler %.2f, SpeedCoupler %.2f\n",
              best[0], best[1]);
}

int main(int argc, char** argv) {
  const double duration = 5.0;
  if (argc > 1 && std::string(argv[1]) == "gear") {
    compareGears(duration);
    return 0;
  }
  const Run reference =
      simulate(settings(model::IntegratorKind::RungeKuttaMerson, 0, 1e-8), vehicle::GearConstraint::CoordinateCoupler, true, duration);
  struct Case {
    const char* name;
    model::IntegratorSettings settings;
    vehicle::GearConstraint gear;
  };
  const Case cases[] = {
      {"RK2 fixed 1 ms", settings(model::IntegratorKind::RungeKutta2, 1e-3, 1e-4), vehicle::GearConstraint::CoordinateCoupler},
      {"RK3 fixed 1 ms", settings(model::IntegratorKind::RungeKutta3, 1e-3, 1e-4), vehicle::GearConstraint::CoordinateCoupler},
      {"RKM fixed 1 ms", settings(model::IntegratorKind::RungeKuttaMerson, 1e-3, 1e-4), vehicle::GearConstraint::CoordinateCoupler},
      {"RK2 fixed 0.5 ms", settings(model::IntegratorKind::RungeKutta2, 5e-4, 1e-4), vehicle::GearConstraint::CoordinateCoupler},
      {"RK3 adaptive 1e-3", settings(model::IntegratorKind::RungeKutta3, 0, 1e-3), vehicle::GearConstraint::CoordinateCoupler},
      {"RKM adaptive 1e-3", settings(model::IntegratorKind::RungeKuttaMerson, 0, 1e-3), vehicle::GearConstraint::CoordinateCoupler},
      {"RKM adaptive 1e-5", settings(model::IntegratorKind::RungeKuttaMerson, 0, 1e-5), vehicle::GearConstraint::CoordinateCoupler},
      {"RK3 fixed 1 ms, SpeedCoupler", settings(model::IntegratorKind::RungeKutta3, 1e-3, 1e-4), vehicle::GearConstraint::SpeedCoupler},
      {"RKM adaptive 1e-5, SpeedCoupler", settings(model::IntegratorKind::RungeKuttaMerson, 0, 1e-5),
       vehicle::GearConstraint::SpeedCoupler},
  };
  std::printf("vehicle + rigid driver, paper feedback at 1 kHz, ramp to 1.8 m/s, %g s\n", duration);
  std::printf("%-34s %11s %7s %7s %12s %13s\n", "case", "sim-s/cpu-s", "steps", "realiz.", "dpitch [deg]",
              "dspeed [m/s]");
  std::printf("%-34s %11.2f %7d %7d %12s %13s\n", "RKM adaptive 1e-8 (reference)", reference.speed,
              reference.steps, reference.realizations, "-", "-");
  for (const Case& c : cases) {
    const Run r = simulate(c.settings, c.gear, true, duration);
    std::printf("%-34s %11.2f %7d %7d %12.2e %13.2e\n", c.name, r.speed, r.steps, r.realizations,
                largestDifference(r.pitch, reference.pitch) * 180 / SimTK::Pi,
                largestDifference(r.forwardSpeed, reference.forwardSpeed));
  }
  std::printf("\nbare vehicle coasting from 2 m/s (no driver, no controller), %g s\n", duration);
  for (const Case& c : {cases[1], cases[6]}) {
    const Run r = simulate(c.settings, c.gear, false, duration);
    std::printf("%-34s %11.2f %7d %7d\n", c.name, r.speed, r.steps, r.realizations);
  }
  return 0;
}
