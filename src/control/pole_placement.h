#pragma once
// State-feedback pole placement for a single-input system z' = A z + B u with u = -G z.

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace ridersim {

using Pole = std::complex<double>;

/// Controllability of (A, B): the rank of [B, AB, ..., A^(n-1)B] and how far it is from singular.
struct Controllability {
  bool controllable = false;
  int rank = 0;
  double conditionNumber = 0;  ///< largest / smallest singular value of the controllability matrix
};

Controllability checkControllability(const Eigen::Matrix4d& A, const Eigen::Vector4d& B);

/// Checks that `poles` can be the closed-loop eigenvalues of a real 4-state system: four of them,
/// finite, strictly in the left half-plane, complex ones in conjugate pairs. Throws InputError with
/// key `key` saying what is wrong.
void validatePoles(const std::vector<Pole>& poles, const std::string& key = "poles");

/// Gains G (u = -G z) that place the eigenvalues of A - B G at `poles`, by Ackermann's formula
/// G = [0 0 0 1] · Ctrb⁻¹ · phi(A), phi the desired characteristic polynomial. Throws InputError if
/// the poles are invalid or (A, B) is not controllable.
Eigen::RowVector4d placePoles(const Eigen::Matrix4d& A, const Eigen::Vector4d& B,
                              const std::vector<Pole>& poles);

/// Coefficients c0..c4 (c4 = 1) of prod (s - p_i), real for conjugate-closed sets.
Eigen::Matrix<double, 5, 1> characteristicPolynomial(const std::vector<Pole>& poles);

/// Eigenvalues of a real 4x4 matrix, sorted by real part then imaginary part.
std::vector<Pole> eigenvalues(const Eigen::Matrix4d& M);

/// Parses a pole list as written on the command line or in a scenario: comma-separated complex
/// numbers "a", "a+bi", "a-bi", or "a±bi" / "a+-bi" for a conjugate pair (e.g. "-5±1.02i,-10±2.03i").
/// Throws InputError with key `key` on a malformed entry.
std::vector<Pole> parsePoles(const std::string& text, const std::string& key = "poles");

}  // namespace ridersim
