#pragma once
// State-feedback pole placement for a single-input system z' = A z + B u with u = -G z.

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace ridersim::control {

using Pole = std::complex<double>;

/// Controllability of (A, B): the rank of [B, AB, ..., A^(n-1)B] and how far it is from singular.
struct Controllability {
  bool controllable = false;
  int rank = 0;
  double conditionNumber = 0;  ///< largest / smallest singular value of the controllability matrix
};

Controllability checkControllability(const Eigen::Matrix4d& A, const Eigen::Vector4d& B);

/// The poles a design accepts [1/s]: real parts in [-kMaxPole, -kMinPoleDecay], imaginary parts within
/// ±kMaxPole. Faster than 1000 1/s is beyond what a 1 kHz controller, the motors (peak torque) and
/// the tires can follow; slower than 0.01 1/s (a 100 s time constant) is no balance at all.
constexpr double kMaxPole = 1000.0;
constexpr double kMinPoleDecay = 0.01;
/// A designed closed loop's eigenvalues must match the poles asked for within this fraction of
/// max(1, |pole|) (repeated poles are sensitive: a 4-fold one moves by about eps^(1/4)).
constexpr double kPoleTolerance = 1e-3;

/// Checks that `poles` can be the closed-loop eigenvalues of a real 4-state system: four of them,
/// finite, strictly in the left half-plane within the bounds above, complex ones in conjugate pairs.
/// Throws InputError with key `key` saying what is wrong.
void validatePoles(const std::vector<Pole>& poles, const std::string& key = "poles");

/// Gains G (u = -G z) that place the eigenvalues of A - B G at `poles`, by Ackermann's formula
/// G = [0 0 0 1] · Ctrb⁻¹ · phi(A), phi the desired characteristic polynomial. The design is then
/// verified: the gains are finite and the eigenvalues of A - B G are the poles (kPoleTolerance).
/// Throws InputError with key `key` if the poles are invalid or cannot be met, with key "model" if
/// (A, B) is not controllable.
Eigen::RowVector4d placePoles(const Eigen::Matrix4d& A, const Eigen::Vector4d& B,
                              const std::vector<Pole>& poles, const std::string& key = "poles");

/// Checks a design: `G` finite and the eigenvalues of A - B G equal to `poles` within kPoleTolerance.
/// Throws InputError with key `key`, saying what the closed loop's eigenvalues are, otherwise.
void verifyDesign(const Eigen::Matrix4d& A, const Eigen::Vector4d& B, const Eigen::RowVector4d& G,
                  const std::vector<Pole>& poles, const std::string& key);

/// The largest distance between `achieved` and `wanted` eigenvalues, each matched to its nearest
/// unmatched partner, relative to max(1, |wanted|).
double poleMismatch(const std::vector<Pole>& achieved, const std::vector<Pole>& wanted);

/// Coefficients c0..c4 (c4 = 1) of prod (s - p_i), real for conjugate-closed sets.
Eigen::Matrix<double, 5, 1> characteristicPolynomial(const std::vector<Pole>& poles);

/// Eigenvalues of a real 4x4 matrix, sorted by real part then imaginary part.
std::vector<Pole> eigenvalues(const Eigen::Matrix4d& M);

/// Parses a pole list as written on the command line or in a scenario: comma-separated complex
/// numbers "a", "a+bi", "a-bi", or "a±bi" / "a+-bi" for a conjugate pair (e.g. "-5±1.02i,-10±2.03i").
/// Throws InputError with key `key` on a malformed entry.
std::vector<Pole> parsePoles(const std::string& text, const std::string& key = "poles");

}  // namespace ridersim::control
