#include "control/pole_placement.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "core/diagnostics.h"

namespace ridersim::control {

namespace {

Eigen::Matrix4d controllabilityMatrix(const Eigen::Matrix4d& A, const Eigen::Vector4d& B) {
  Eigen::Matrix4d C;
  Eigen::Vector4d column = B;
  for (int k = 0; k < 4; ++k) {
    C.col(k) = column;
    column = A * column;
  }
  return C;
}

std::string formatPole(const Pole& p) {
  if (p.imag() == 0) return fmt::format("{:g}", p.real());
  return fmt::format("{:g}{:+g}i", p.real(), p.imag());
}

/// Longest text accepted for one pole (e.g. "-10.125e+00+-2.0312e+00i" has 25 characters).
constexpr std::size_t kLongestPole = 64;

/// A number matched by parsePoles' pattern. Beyond a double is an error here; a number too small for
/// one (1e-400, a denormal) is read as it rounds and refused by validatePoles' range.
double readNumber(const std::string& digits, const std::string& item, const std::string& key) {
  errno = 0;
  const double value = std::strtod(digits.c_str(), nullptr);
  if (errno == ERANGE && std::abs(value) > 1)
    throw InputError(key, fmt::format("'{}' in pole '{}' is beyond the range of a double", digits, item));
  return value;
}

}  // namespace

Controllability checkControllability(const Eigen::Matrix4d& A, const Eigen::Vector4d& B) {
  // Rank by singular values relative to the largest one (numerical rank).
  Eigen::Matrix4d C = controllabilityMatrix(A, B);
  // Dynamic-size decompositions: the fixed-size 4x4 instantiations gave the same numbers but took
  // most of this file's compile time (about 50 s at -O3).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
  const Eigen::VectorXd s = svd.singularValues();
  Controllability out;
  const double tolerance = s(0) * 1e-10;
  out.rank = static_cast<int>((s.array() > tolerance).count());
  out.controllable = out.rank == 4;
  out.conditionNumber = s(3) > 0 ? s(0) / s(3) : INFINITY;
  return out;
}

void validatePoles(const std::vector<Pole>& poles, const std::string& key) {
  if (poles.size() != 4)
    throw InputError(key, fmt::format("the planar model has 4 states, so 4 poles are needed; "
                                          "found {}",
                                          poles.size()));
  std::vector<bool> paired(poles.size(), false);
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const Pole& p = poles[i];
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
      throw InputError(key, "every pole must be a finite number");
    if (!(p.real() < 0))
      throw InputError(key, fmt::format("pole {} is not in the left half-plane (real part must "
                                            "be < 0 for a stable closed loop)",
                                            formatPole(p)));
    if (p.real() < -kMaxPole || std::abs(p.imag()) > kMaxPole || p.real() > -kMinPoleDecay)
      throw InputError(key, fmt::format("pole {} is outside the range a design accepts: real part in [{:g}, {:g}] "
                                        "1/s, imaginary part within ±{:g} 1/s",
                                        formatPole(p), -kMaxPole, -kMinPoleDecay, kMaxPole));
    if (p.imag() == 0 || paired[i]) continue;
    bool found = false;
    for (std::size_t j = i + 1; j < poles.size() && !found; ++j) {
      const double scale = std::max(1.0, std::abs(p));
      if (!paired[j] && std::abs(poles[j] - std::conj(p)) <= 1e-12 * scale) {
        paired[i] = paired[j] = true;
        found = true;
      }
    }
    if (!found)
      throw InputError(key, fmt::format("pole {} has no complex conjugate {}: a real system's "
                                            "poles come in conjugate pairs",
                                            formatPole(p), formatPole(std::conj(p))));
  }
}

Eigen::Matrix<double, 5, 1> characteristicPolynomial(const std::vector<Pole>& poles) {
  // Multiply out prod (s - p_i), lowest power first.
  std::vector<Pole> c{1.0};
  for (const Pole& p : poles) {
    std::vector<Pole> next(c.size() + 1, 0.0);
    for (std::size_t k = 0; k < c.size(); ++k) {
      next[k + 1] += c[k];
      next[k] -= p * c[k];
    }
    c = next;
  }
  Eigen::Matrix<double, 5, 1> out = Eigen::Matrix<double, 5, 1>::Zero();
  for (std::size_t k = 0; k < c.size() && k < 5; ++k) out(static_cast<int>(k)) = c[k].real();
  return out;
}

double poleMismatch(const std::vector<Pole>& achieved, const std::vector<Pole>& wanted) {
  if (achieved.size() != wanted.size()) return INFINITY;
  std::vector<bool> used(achieved.size(), false);
  double worst = 0;
  for (const Pole& w : wanted) {
    std::size_t best = achieved.size();
    for (std::size_t k = 0; k < achieved.size(); ++k)
      if (!used[k] && (best == achieved.size() || std::abs(achieved[k] - w) < std::abs(achieved[best] - w))) best = k;
    used[best] = true;
    const double d = std::abs(achieved[best] - w) / std::max(1.0, std::abs(w));
    worst = std::isfinite(d) ? std::max(worst, d) : INFINITY;
  }
  return worst;
}

Eigen::RowVector4d placePoles(const Eigen::Matrix4d& A, const Eigen::Vector4d& B,
                              const std::vector<Pole>& poles, const std::string& key) {
  validatePoles(poles, key);
  if (!A.allFinite() || !B.allFinite())
    throw InputError("model", "the linearized model holds a number that is not finite: check the vehicle's masses "
                              "and lengths");
  const Controllability ctrb = checkControllability(A, B);
  if (!ctrb.controllable)
    throw InputError("model", fmt::format("the linearized model is not controllable (controllability "
                                          "matrix rank {} of 4): no state feedback can place its "
                                          "poles; check the vehicle's masses and lengths",
                                          ctrb.rank));
  const Eigen::Matrix<double, 5, 1> c = characteristicPolynomial(poles);
  // phi(A) = A^4 + c3 A^3 + c2 A^2 + c1 A + c0 I, by Horner's scheme.
  Eigen::Matrix4d phi = Eigen::Matrix4d::Identity();
  for (int k = 3; k >= 0; --k) phi = phi * A + c(k) * Eigen::Matrix4d::Identity();
  // G = e4ᵀ Ctrb⁻¹ phi(A): solve Ctrbᵀ w = e4 rather than inverting.
  const Eigen::Matrix4d C = controllabilityMatrix(A, B);
  const Eigen::Vector4d w = C.transpose().fullPivLu().solve(Eigen::Vector4d::UnitW());
  const Eigen::RowVector4d G = w.transpose() * phi;
  // Ackermann's formula is ill-conditioned for fast poles on a badly scaled model: check the result.
  verifyDesign(A, B, G, poles, key);
  return G;
}

void verifyDesign(const Eigen::Matrix4d& A, const Eigen::Vector4d& B, const Eigen::RowVector4d& G,
                  const std::vector<Pole>& poles, const std::string& key) {
  if (!G.allFinite())
    throw InputError(key, "the design gives gains that are not finite numbers: choose poles nearer the "
                          "open-loop ones (e.g. the paper's -5±1.02i, -10±2.03i)");
  const Eigen::Matrix4d closedLoop = A - B * G;
  const double mismatch = poleMismatch(eigenvalues(closedLoop), poles);
  if (!(mismatch <= kPoleTolerance)) {
    std::string achieved;
    for (const Pole& p : eigenvalues(closedLoop)) achieved += (achieved.empty() ? "" : ", ") + formatPole(p);
    throw InputError(key, fmt::format("the gains do not place the poles: the closed loop's eigenvalues are {} "
                                      "(off by {:.2g} of the poles asked for, more than {:g}); choose poles nearer "
                                      "the open-loop ones",
                                      achieved, mismatch, kPoleTolerance));
  }
}

std::vector<Pole> eigenvalues(const Eigen::Matrix4d& M) {
  // Eigen asserts on non-finite input: no such matrix may reach it.
  if (!M.allFinite()) return std::vector<Pole>(4, Pole(NAN, NAN));
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(M, false);  // dynamic size: see checkControllability
  std::vector<Pole> out;
  for (int k = 0; k < 4; ++k) out.push_back(solver.eigenvalues()(k));
  std::sort(out.begin(), out.end(), [](const Pole& a, const Pole& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

std::vector<Pole> parsePoles(const std::string& text, const std::string& key) {
  // Normalise the plus-minus sign (UTF-8 "±") to "+-".
  std::string s = text;
  for (std::size_t at; (at = s.find("\xC2\xB1")) != std::string::npos;) s.replace(at, 2, "+-");
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char ch) { return std::isspace(ch); }),
          s.end());

  static const std::regex entry(
      R"(^([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)(?:(\+-|-\+|\+|-)((?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?[ij])?$)");
  std::vector<Pole> poles;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? comma : comma - start);
    std::smatch m;
    // libstdc++'s regex recurses once per character: a pole is short, a long item is an error
    // rather than a deep recursion.
    if (item.size() > kLongestPole || !std::regex_match(item, m, entry))
      throw InputError(key, fmt::format("cannot read '{}' as a pole; write a real number (-3), a "
                                        "complex one (-5+1.02i) or a conjugate pair (-5±1.02i)",
                                        item));
    const double re = readNumber(m[1].str(), item, key);
    if (!m[2].matched) {
      poles.emplace_back(re, 0.0);
    } else {
      const double im = m[3].matched ? readNumber(m[3].str(), item, key) : 1.0;
      const std::string sign = m[2].str();
      if (sign == "+-" || sign == "-+") {
        poles.emplace_back(re, im);
        poles.emplace_back(re, -im);
      } else {
        poles.emplace_back(re, sign == "+" ? im : -im);
      }
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return poles;
}

}  // namespace ridersim::control
