#pragma once
// The balance controller's design, as in the paper's section V: the linearized planar model, its
// open-loop eigenvalues and controllability, the pole-placement gains, and the closed-loop modal
// analysis in physical coordinates (theta, phi).

#include <vector>

#include "control/planar_model.h"
#include "control/pole_placement.h"

namespace ridersim::control {

/// One closed-loop mode of z' = (A - B G) z: an eigenvalue (or conjugate pair) and the shape of its
/// eigenvector in physical coordinates.
struct ClosedLoopMode {
  Pole eigenvalue;           ///< the member of the pair with Im >= 0
  double naturalFrequency;   ///< |lambda| [rad/s]
  double dampingRatio;       ///< -Re(lambda)/|lambda|
  /// theta/phi of the eigenvector, i.e. the shape with phi normalised to 1. For an underdamped
  /// pair it is complex; `shapeTheta` is its real part (the in-phase component the paper prints).
  std::complex<double> thetaOverPhi;
  double shapeTheta;
};

/// A mode of the closed loop's position feedback alone: M x'' + (K + B_f G_p) x = 0, the velocity
/// gains G_s left out. Its shapes are real; they are the mode shapes the paper prints in section V
/// (X1 = [-0.2047, 1], X2 = [-0.1145, 1]), whereas the frequencies it prints are |lambda| of the full
/// closed loop (ClosedLoopMode::naturalFrequency).
struct StiffnessMode {
  double frequency;   ///< sqrt of the eigenvalue of M⁻¹(K + B_f G_p) [rad/s]
  double shapeTheta;  ///< theta with phi normalised to 1
};

struct ControllerDesign {
  PlanarParameters parameters;
  LinearPlanarModel model;
  std::vector<Pole> openLoopEigenvalues;
  Controllability controllability;
  std::vector<Pole> requestedPoles;
  Eigen::RowVector4d gains;              ///< G, with C = -G z
  std::vector<Pole> closedLoopEigenvalues;
  std::vector<ClosedLoopMode> modes;     ///< fastest first
  std::vector<StiffnessMode> stiffnessModes;  ///< highest frequency first
};

/// The paper's design poles: -5 ± 1.02i, -10 ± 2.03i [1/s].
std::vector<Pole> paperPoles();

/// Designs the controller for `parameters` and `poles` (validated and verified, see placePoles;
/// InputError with key `key`, or "model" for an uncontrollable model, if unusable).
ControllerDesign designController(const PlanarParameters& parameters, const std::vector<Pole>& poles,
                                  const std::string& key = "poles");

/// The closed-loop modes of A - B G in physical coordinates, one per conjugate pair or real pole.
std::vector<ClosedLoopMode> closedLoopModes(const Eigen::Matrix4d& closedLoopA);

/// The undamped modes of M x'' + (K + B_f G_p) x = 0 for the position gains G_p = G(0..1).
/// Empty if they are not both real oscillations (the position gains do not stiffen both coordinates).
std::vector<StiffnessMode> stiffnessModes(const LinearPlanarModel& model, const Eigen::RowVector4d& gains);

}  // namespace ridersim::control
