#include "control/loaded_planar_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridersim::control {

namespace {

// The open plant q'' = Minv·(Q(q, q') + B_C·C) as first-order rows, for the 6 mechanical states
// s = [q, q']: returns (A6, b6) with s' = A6·s + b6·C.
struct LoadedPlant {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::Matrix<double, 6, 1> b;
};

LoadedPlant loadedPlant(const PlanarParameters& p, const WheelLoad& load) {
  const double M = p.bodyMass, J = p.bodyInertia, l = p.comHeight, m = p.wheelMass, Jr = p.wheelInertia;
  const double R = p.wheelRadius, g = p.gravity * load.fraction, c = load.slipDamping * load.fraction;
  Eigen::Matrix3d mass;
  mass << M + 2 * m, M * l, 0,
          M * l, M * l * l + J, 0,
          0, 0, 2 * Jr;
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();
  stiffness(1, 1) = -M * g * l;
  // F = c·(R phi' - x') acts +F on x and -F·R on phi.
  Eigen::Matrix3d damping;
  damping << c, 0, -c * R,
             0, 0, 0,
             -c * R, 0, c * R * R;
  const Eigen::Vector3d input(0, -1, 1);
  const Eigen::Matrix3d Minv = mass.inverse();
  LoadedPlant plant;
  plant.A.setZero();
  plant.A.topRightCorner<3, 3>().setIdentity();
  plant.A.bottomLeftCorner<3, 3>() = -Minv * stiffness;
  plant.A.bottomRightCorner<3, 3>() = -Minv * damping;
  plant.b.setZero();
  plant.b.tail<3>() = Minv * input;
  return plant;
}

// Eigenvalues of a loop, less the zeros of conserved momenta.
std::vector<Pole> movingEigenvalues(const Eigen::MatrixXd& closedLoop) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(closedLoop, false);
  std::vector<Pole> out;
  for (int k = 0; k < closedLoop.rows(); ++k)
    if (std::abs(solver.eigenvalues()(k)) > 1e-7) out.push_back(solver.eigenvalues()(k));
  return out;
}

}  // namespace

Eigen::MatrixXd paperLoopOnLoad(const PlanarParameters& p, const WheelLoad& load, const Eigen::RowVector4d& G) {
  const LoadedPlant plant = loadedPlant(p, load);
  // C = -G·[theta, phi, theta', phi'] on s = [x, theta, phi, x', theta', phi'].
  Eigen::Matrix<double, 1, 6> K = Eigen::Matrix<double, 1, 6>::Zero();
  K(1) = G(0);
  K(2) = G(1);
  K(4) = G(2);
  K(5) = G(3);
  return plant.A - plant.b * K;
}

namespace {

/// The product loop with the position reference fixed at 0.
Eigen::MatrixXd productLoopOnFixedReference(const PlanarParameters& p, const WheelLoad& load,
                                            const ProductLinearLaw& law) {
  const LoadedPlant plant = loadedPlant(p, load);
  const double R = p.wheelRadius;
  const Eigen::RowVector4d& G = law.gains;
  if (law.crossover <= 0) {
    // Ideal estimate: x_hat = x, v_hat = x'.
    Eigen::Matrix<double, 1, 6> K = Eigen::Matrix<double, 1, 6>::Zero();
    K(0) = G(1) / R;
    K(1) = G(0);
    K(3) = G(3) / R - law.slipGain / R;
    K(4) = G(2);
    K(5) = law.slipGain;
    return plant.A - plant.b * K;
  }
  // s = [x, theta, phi, x', theta', phi', v_hat, x_hat].
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 8);
  Eigen::RowVectorXd K = Eigen::RowVectorXd::Zero(8);
  K(1) = G(0);
  K(4) = G(2);
  K(5) = law.slipGain;
  K(6) = G(3) / R - law.slipGain / R;
  K(7) = G(1) / R;
  A.topLeftCorner<6, 6>() = plant.A;
  A.topRows<6>() -= plant.b * K;
  // v_hat' = x'' + w_c·(R phi' - v_hat): x'' is row 3 of the closed mechanical rows.
  A.row(6) = A.row(3);
  A(6, 5) += law.crossover * R;
  A(6, 6) -= law.crossover;
  A(7, 6) = 1;
  return A;
}

}  // namespace

Eigen::MatrixXd productLoopOnLoad(const PlanarParameters& p, const WheelLoad& load, const ProductLinearLaw& law) {
  const Eigen::MatrixXd fixed = productLoopOnFixedReference(p, load, law);
  if (law.positionLeak <= 0) return fixed;
  // x_r enters C = -G_2·(x_hat - x_r)/R as +G_2/R, the opposite of x_hat's column, and leaks toward
  // x_hat (state 0 with an ideal estimate, the last one with the filter).
  const Eigen::Index n = fixed.rows(), xHat = law.crossover <= 0 ? 0 : n - 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  A.topLeftCorner(n, n) = fixed;
  const LoadedPlant plant = loadedPlant(p, load);
  A.block(0, n, 6, 1) = plant.b * (law.gains(1) / p.wheelRadius);
  if (law.crossover > 0) A(6, n) = A(3, n);  // v_hat' carries x'' (row 3)
  A(n, xHat) = 1 / law.positionLeak;
  A(n, n) = -1 / law.positionLeak;
  return A;
}

double largestRealPart(const Eigen::MatrixXd& closedLoop) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const Pole& e : movingEigenvalues(closedLoop)) worst = std::max(worst, e.real());
  return worst;
}

double leastDampingRatio(const Eigen::MatrixXd& closedLoop) {
  double least = std::numeric_limits<double>::infinity();
  for (const Pole& e : movingEigenvalues(closedLoop)) least = std::min(least, -e.real() / std::abs(e));
  return least;
}

}  // namespace ridersim::control
