// ridersim design: the balance controller of the paper's section V for a vehicle file.

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/print_diagnostics.h"
#include "control/controller_design.h"
#include "core/paths.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::cli {

namespace {

struct DesignOptions {
  std::string vehicle = dataPath("bodies/vehicle.yaml");
  std::string poles = "-5±1.02i,-10±2.03i";
  bool json = false;
  bool includeRotor = false;
};

nlohmann::json complexList(const std::vector<control::Pole>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const control::Pole& p : values) out.push_back({p.real(), p.imag()});
  return out;
}

std::string formatComplex(const control::Pole& p) {
  if (p.imag() == 0) return fmt::format("{:.6g}", p.real());
  return fmt::format("{:.6g} {} {:.6g}i", p.real(), p.imag() < 0 ? '-' : '+', std::abs(p.imag()));
}

nlohmann::json toJson(const control::ControllerDesign& d) {
  nlohmann::json j;
  j["gains"] = {d.gains(0), d.gains(1), d.gains(2), d.gains(3)};
  j["open_loop_eigenvalues"] = complexList(d.openLoopEigenvalues);
  j["controllable"] = d.controllability.controllable;
  j["controllability_condition_number"] = d.controllability.conditionNumber;
  j["requested_poles"] = complexList(d.requestedPoles);
  j["closed_loop_eigenvalues"] = complexList(d.closedLoopEigenvalues);
  nlohmann::json frequencies = nlohmann::json::array(), damping = nlohmann::json::array(),
                 dampedShapes = nlohmann::json::array();
  for (const control::ClosedLoopMode& m : d.modes) {
    frequencies.push_back(m.naturalFrequency);
    damping.push_back(m.dampingRatio);
    dampedShapes.push_back({m.thetaOverPhi.real(), m.thetaOverPhi.imag()});
  }
  nlohmann::json shapes = nlohmann::json::array(), stiffnessFrequencies = nlohmann::json::array();
  for (const control::StiffnessMode& m : d.stiffnessModes) {
    shapes.push_back({m.shapeTheta, 1.0});
    stiffnessFrequencies.push_back(m.frequency);
  }
  j["natural_frequencies_rad_s"] = frequencies;
  j["damping_ratios"] = damping;
  j["mode_shapes"] = shapes;
  j["mode_shapes_frequencies_rad_s"] = stiffnessFrequencies;
  j["damped_mode_shapes_theta_over_phi"] = dampedShapes;
  return j;
}

void printText(const control::ControllerDesign& d, const std::string& vehicleFile) {
  const control::PlanarParameters& p = d.parameters;
  std::cout << fmt::format("Balance controller design (paper, section V) for {}\n\n", vehicleFile);
  std::cout << fmt::format(
      "Planar model: M = {:g} kg, J = {:g} kg·m², l = {:g} m, m = {:g} kg, J_r = {:g} kg·m², "
      "R = {:g} m, g = {:g} m/s²\n",
      p.bodyMass, p.bodyInertia, p.comHeight, p.wheelMass, p.wheelInertia, p.wheelRadius, p.gravity);
  std::cout << "Open-loop eigenvalues [1/s]:";
  for (const control::Pole& e : d.openLoopEigenvalues) std::cout << "  " << formatComplex(e);
  std::cout << fmt::format("\nControllable: {} (rank {}, condition number {:.3g})\n\n",
                           d.controllability.controllable ? "yes" : "no", d.controllability.rank,
                           d.controllability.conditionNumber);
  std::cout << "Requested poles [1/s]:";
  for (const control::Pole& e : d.requestedPoles) std::cout << "  " << formatComplex(e);
  std::cout << fmt::format(
      "\nGains G (C = -G·[theta, phi, theta', phi']): [{:.1f}, {:.1f}, {:.1f}, {:.1f}]\n"
      "  units N·m/rad, N·m/rad, N·m·s/rad, N·m·s/rad\n",
      d.gains(0), d.gains(1), d.gains(2), d.gains(3));
  std::cout << "Closed-loop eigenvalues [1/s]:";
  for (const control::Pole& e : d.closedLoopEigenvalues) std::cout << "  " << formatComplex(e);
  std::cout << "\n\nClosed-loop natural frequencies |lambda| (the paper's omega):\n";
  for (std::size_t k = 0; k < d.modes.size(); ++k) {
    const control::ClosedLoopMode& m = d.modes[k];
    std::cout << fmt::format("  omega{} = {:.3f} rad/s, damping ratio {:.3f}; eigenvector theta/phi = {}\n",
                             k + 1, m.naturalFrequency, m.dampingRatio, formatComplex(m.thetaOverPhi));
  }
  std::cout << "Closed-loop mode shapes X = [theta, phi] (the paper's X; undamped modes of\n"
               "M x'' + (K + B_f G_p) x = 0, phi normalised to 1):\n";
  if (d.stiffnessModes.empty()) std::cout << "  none: the position feedback is not oscillatory\n";
  for (std::size_t k = 0; k < d.stiffnessModes.size(); ++k) {
    const control::StiffnessMode& m = d.stiffnessModes[k];
    std::cout << fmt::format("  X{} = [{:.4f}, 1]  (undamped frequency {:.3f} rad/s)\n", k + 1,
                             m.shapeTheta, m.frequency);
  }
}

}  // namespace

void addDesignCommand(CLI::App& app) {
  auto options = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Design the balance controller by pole placement on the paper's planar model");
  cmd->footer("Example: ridersim design --poles \"-6±1.5i,-12±2i\" --json");
  cmd->add_option("--vehicle", options->vehicle, "Vehicle file (YAML)")->capture_default_str();
  cmd->add_option("--poles", options->poles,
                  "Closed-loop poles [1/s]: comma-separated, \"a\", \"a+bi\" or \"a±bi\"")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  cmd->add_flag("--include-rotor-inertia", options->includeRotor,
                "Add the motor rotors' reflected inertia to the wheels (the paper leaves it out)");
  cmd->callback([options] {
    const vehicle::LoadedVehicle vehicle = vehicle::loadVehicleSpec(options->vehicle);
    printWarnings(vehicle.warnings);
    const std::vector<control::Pole> poles = control::parsePoles(options->poles, "--poles");
    control::validatePoles(poles, "--poles");
    control::PlanarLumping lumping;
    lumping.includeRotorInertia = options->includeRotor;
    const control::ControllerDesign design = control::designController(control::planarParametersFrom(vehicle.spec, lumping), poles, "--poles");
    if (options->json)
      std::cout << toJson(design).dump(2) << '\n';
    else
      printText(design, options->vehicle);
  });
}

}  // namespace ridersim::cli
