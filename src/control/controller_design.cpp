#include "control/controller_design.h"

#include <algorithm>

namespace ridersim::control {

std::vector<Pole> paperPoles() { return {{-5, 1.02}, {-5, -1.02}, {-10, 2.03}, {-10, -2.03}}; }

std::vector<ClosedLoopMode> closedLoopModes(const Eigen::Matrix4d& closedLoopA) {
  // Dynamic-size solvers here and below: the fixed-size instantiations take far longer to compile.
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(closedLoopA, true);
  std::vector<ClosedLoopMode> modes;
  for (int k = 0; k < 4; ++k) {
    const Pole lambda = solver.eigenvalues()(k);
    if (lambda.imag() < 0) continue;  // one member per conjugate pair
    const Eigen::Vector4cd v = solver.eigenvectors().col(k);
    ClosedLoopMode mode;
    mode.eigenvalue = lambda;
    mode.naturalFrequency = std::abs(lambda);
    mode.dampingRatio = -lambda.real() / std::abs(lambda);
    // The first two states are the physical coordinates (theta, phi); normalise phi to 1.
    mode.thetaOverPhi = v(0) / v(1);
    mode.shapeTheta = mode.thetaOverPhi.real();
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const ClosedLoopMode& a, const ClosedLoopMode& b) {
    return a.naturalFrequency > b.naturalFrequency;
  });
  return modes;
}

std::vector<StiffnessMode> stiffnessModes(const LinearPlanarModel& model,
                                          const Eigen::RowVector4d& gains) {
  const Eigen::Matrix2d closedStiffness =
      model.stiffness + model.input * gains.head<2>();  // K + B_f G_p
  const Eigen::Matrix2d D = model.mass.inverse() * closedStiffness;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(D, true);
  std::vector<StiffnessMode> modes;
  for (int k = 0; k < 2; ++k) {
    const std::complex<double> w2 = solver.eigenvalues()(k);
    const Eigen::Vector2cd v = solver.eigenvectors().col(k);
    // Not an oscillation (the position gains do not stiffen both coordinates): no such modes.
    if (std::abs(w2.imag()) > 1e-9 * std::abs(w2) || w2.real() <= 0 || std::abs(v(1)) == 0) return {};
    modes.push_back({std::sqrt(w2.real()), (v(0) / v(1)).real()});
  }
  std::sort(modes.begin(), modes.end(),
            [](const StiffnessMode& a, const StiffnessMode& b) { return a.frequency > b.frequency; });
  return modes;
}

ControllerDesign designController(const PlanarParameters& parameters, const std::vector<Pole>& poles,
                                  const std::string& key) {
  ControllerDesign d;
  d.parameters = parameters;
  d.model = linearizePlanarModel(parameters);
  d.requestedPoles = poles;
  d.gains = placePoles(d.model.A, d.model.B, poles, key);  // checks the model is finite and controllable
  d.openLoopEigenvalues = eigenvalues(d.model.A);
  d.controllability = checkControllability(d.model.A, d.model.B);
  const Eigen::Matrix4d closedLoop = d.model.A - d.model.B * d.gains;
  d.closedLoopEigenvalues = eigenvalues(closedLoop);
  d.modes = closedLoopModes(closedLoop);
  d.stiffnessModes = stiffnessModes(d.model, d.gains);
  return d;
}

}  // namespace ridersim::control
