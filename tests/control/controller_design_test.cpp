// The controller design of the paper's section V: gains, closed-loop eigenvalues, modes.

#include <gtest/gtest.h>

#include <cmath>

#include "control/controller_design.h"
#include "core/diagnostics.h"
#include "core/paths.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

control::PlanarParameters paperParameters() {
  return control::planarParametersFrom(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec);
}

// Hand calculation of eq. 15 with Table IV: M l² + J = 89·0.71² + 30.19 = 75.0549,
// M R l = 89·0.22·0.71 = 13.9018, 2 m R² + 2 J_r + M R² = 0.2904 + 0.14 + 4.3076 = 4.738.
TEST(PlanarModel, MassMatrixMatchesEquation15ByHand) {
  const control::LinearPlanarModel model = control::linearizePlanarModel(paperParameters());
  EXPECT_NEAR(model.mass(0, 0), 75.0549, 1e-9);
  EXPECT_NEAR(model.mass(0, 1), 13.9018, 1e-9);
  EXPECT_NEAR(model.mass(1, 0), 13.9018, 1e-9);
  EXPECT_NEAR(model.mass(1, 1), 4.738, 1e-9);
  EXPECT_NEAR(model.stiffness(0, 0), -89 * 9.81 * 0.71, 1e-9);
  EXPECT_DOUBLE_EQ(model.input(0), -1);
  EXPECT_DOUBLE_EQ(model.input(1), 1);
}

TEST(PlanarModel, InputMatrixIsMassInverseTimesBf) {
  const control::LinearPlanarModel model = control::linearizePlanarModel(paperParameters());
  const Eigen::Vector2d MB = model.mass * model.B.tail<2>();
  EXPECT_NEAR(MB(0), -1, 1e-12);
  EXPECT_NEAR(MB(1), 1, 1e-12);
  EXPECT_EQ(model.B.head<2>().norm(), 0);
}

TEST(PlanarModel, OpenLoopHasExactlyOneUnstableRealEigenvalue) {
  const control::LinearPlanarModel model = control::linearizePlanarModel(paperParameters());
  const std::vector<control::Pole> eig = control::eigenvalues(model.A);
  int unstable = 0;
  for (const control::Pole& e : eig)
    if (e.real() > 1e-9) {
      ++unstable;
      EXPECT_NEAR(e.imag(), 0, 1e-12);
    }
  EXPECT_EQ(unstable, 1);
  // Two zero eigenvalues (phi is cyclic) and a stable mirror of the unstable one:
  // lambda² = M g l · M22 / det(M).
  const double det = model.mass.determinant();
  const double expected = std::sqrt(89 * 9.81 * 0.71 * model.mass(1, 1) / det);
  EXPECT_NEAR(eig.back().real(), expected, 1e-9 * expected);
  EXPECT_NEAR(eig.front().real(), -expected, 1e-9 * expected);
}

TEST(ControllerDesign, ReproducesThePapersGains) {
  const control::ControllerDesign d = control::designController(paperParameters(), control::paperPoles());
  const double paper[4] = {-6423, -709, -2215, -409};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(d.gains(k), paper[k], 0.005 * std::abs(paper[k])) << "gain " << k;
}

TEST(ControllerDesign, ClosedLoopHasTheRequestedPoles) {
  const control::ControllerDesign d = control::designController(paperParameters(), control::paperPoles());
  std::vector<control::Pole> requested = control::paperPoles();
  std::sort(requested.begin(), requested.end(), [](const control::Pole& a, const control::Pole& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  ASSERT_EQ(d.closedLoopEigenvalues.size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_LE(std::abs(d.closedLoopEigenvalues[k] - requested[k]), 1e-6 * std::abs(requested[k]));
}

TEST(ControllerDesign, NaturalFrequenciesAndModesMatchThePaper) {
  const control::ControllerDesign d = control::designController(paperParameters(), control::paperPoles());
  ASSERT_EQ(d.modes.size(), 2u);
  EXPECT_NEAR(d.modes[0].naturalFrequency, 10.2, 0.02 * 10.2);
  EXPECT_NEAR(d.modes[1].naturalFrequency, 5.1, 0.02 * 5.1);
  ASSERT_EQ(d.stiffnessModes.size(), 2u);
  EXPECT_NEAR(d.stiffnessModes[0].shapeTheta, -0.2047, 0.02 * 0.2047);
  EXPECT_NEAR(d.stiffnessModes[1].shapeTheta, -0.1145, 0.02 * 0.1145);
}

// The mode shapes are eigenvectors: (K + B_f G_p - w² M) X = 0 holds for each.
TEST(ControllerDesign, StiffnessModesSatisfyTheirEigenproblem) {
  const control::ControllerDesign d = control::designController(paperParameters(), control::paperPoles());
  const Eigen::Matrix2d Kc = d.model.stiffness + d.model.input * d.gains.head<2>();
  for (const control::StiffnessMode& m : d.stiffnessModes) {
    const Eigen::Vector2d X(m.shapeTheta, 1.0);
    const Eigen::Vector2d residual = (Kc - m.frequency * m.frequency * d.model.mass) * X;
    EXPECT_LT(residual.norm(), 1e-9 * Kc.norm());
  }
}

// The damped closed-loop eigenvectors satisfy (lambda² M + lambda B_f G_s + K + B_f G_p) X = 0.
TEST(ControllerDesign, DampedModesSatisfyTheQuadraticEigenproblem) {
  const control::ControllerDesign d = control::designController(paperParameters(), control::paperPoles());
  const Eigen::Matrix2cd Kc = (d.model.stiffness + d.model.input * d.gains.head<2>()).cast<std::complex<double>>();
  const Eigen::Matrix2cd Cc = (d.model.input * d.gains.tail<2>()).cast<std::complex<double>>();
  const Eigen::Matrix2cd M = d.model.mass.cast<std::complex<double>>();
  for (const control::ClosedLoopMode& m : d.modes) {
    const control::Pole l = m.eigenvalue;
    const Eigen::Vector2cd X(m.thetaOverPhi, 1.0);
    EXPECT_LT(((l * l) * M * X + l * Cc * X + Kc * X).norm(), 1e-9 * Kc.norm());
  }
}

// Other pole sets: the closed loop must have exactly those poles.
class PoleSets : public ::testing::TestWithParam<std::vector<control::Pole>> {};

TEST_P(PoleSets, ClosedLoopEigenvaluesEqualTheRequest) {
  const control::ControllerDesign d = control::designController(paperParameters(), GetParam());
  std::vector<control::Pole> requested = GetParam();
  std::sort(requested.begin(), requested.end(), [](const control::Pole& a, const control::Pole& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  for (int k = 0; k < 4; ++k)
    EXPECT_LE(std::abs(d.closedLoopEigenvalues[k] - requested[k]), 1e-6 * std::abs(requested[k]))
        << "pole " << k;
  // The characteristic polynomial of A - BG has the requested coefficients.
  const Eigen::Matrix4d Ac = d.model.A - d.model.B * d.gains;
  const Eigen::Matrix<double, 5, 1> c = control::characteristicPolynomial(GetParam());
  Eigen::Matrix4d phi = Eigen::Matrix4d::Identity();
  for (int k = 3; k >= 0; --k) phi = phi * Ac + c(k) * Eigen::Matrix4d::Identity();
  EXPECT_LT(phi.norm(), 1e-6 * c(0));  // Cayley-Hamilton: phi(Ac) = 0
}

INSTANTIATE_TEST_SUITE_P(
    Several, PoleSets,
    ::testing::Values(std::vector<control::Pole>{{-1, 0}, {-2, 0}, {-3, 0}, {-4, 0}},
                      std::vector<control::Pole>{{-6, 0}, {-6.5, 0}, {-3, 2}, {-3, -2}},
                      std::vector<control::Pole>{{-2, 1}, {-2, -1}, {-8, 4}, {-8, -4}},
                      std::vector<control::Pole>{{-12, 0}, {-12.5, 0}, {-13, 0}, {-14, 0}},
                      std::vector<control::Pole>{{-0.5, 0.1}, {-0.5, -0.1}, {-20, 0}, {-25, 0}}));

TEST(PolePlacement, RejectsPolesThatAreNotConjugatePairs) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  EXPECT_THROW(control::placePoles(m.A, m.B, {{-5, 1}, {-5, -1.5}, {-3, 0}, {-4, 0}}), InputError);
  EXPECT_THROW(control::placePoles(m.A, m.B, {{-5, 1}, {-2, 0}, {-3, 0}, {-4, 0}}), InputError);
}

TEST(PolePlacement, RejectsPolesOutsideTheLeftHalfPlane) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  EXPECT_THROW(control::placePoles(m.A, m.B, {{1, 0}, {-2, 0}, {-3, 0}, {-4, 0}}), InputError);
  EXPECT_THROW(control::placePoles(m.A, m.B, {{0, 1}, {0, -1}, {-3, 0}, {-4, 0}}), InputError);
}

TEST(PolePlacement, RefusesPolesBeyondTheBoundsADesignAccepts) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  for (const std::vector<control::Pole>& poles : {std::vector<control::Pole>{{-1e300, 0}, {-2, 0}, {-3, 0}, {-4, 0}},
                                         std::vector<control::Pole>{{-5, 1e200}, {-5, -1e200}, {-3, 0}, {-4, 0}},
                                         std::vector<control::Pole>{{-1e-310, 0}, {-2, 0}, {-3, 0}, {-4, 0}},
                                         std::vector<control::Pole>{{-1001, 0}, {-2, 0}, {-3, 0}, {-4, 0}}}) {
    try {
      control::placePoles(m.A, m.B, poles, "controller.poles");
      FAIL() << "accepted " << poles[0];
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().at(0).key, "controller.poles");
      EXPECT_NE(e.diagnostics().at(0).message.find("outside the range a design accepts"), std::string::npos);
    }
  }
}

TEST(PolePlacement, AcceptedDesignsHaveFiniteGainsAndTheirPolesAtTheEdgesOfTheBounds) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  for (const std::vector<control::Pole>& poles :
       {std::vector<control::Pole>{{-5, 0}, {-5, 0}, {-5, 0}, {-5, 0}},  // a 4-fold pole: the most sensitive
        std::vector<control::Pole>{{-0.01, 0}, {-0.02, 0}, {-0.03, 0}, {-0.04, 0}},
        std::vector<control::Pole>{{-5, 1000}, {-5, -1000}, {-10, 2}, {-10, -2}}}) {
    const Eigen::RowVector4d G = control::placePoles(m.A, m.B, poles);
    EXPECT_TRUE(G.allFinite());
    EXPECT_LE(control::poleMismatch(control::eigenvalues(m.A - m.B * G), poles), control::kPoleTolerance) << poles[0];
  }
}

TEST(PolePlacement, ADesignWhoseGainsDoNotPlaceThePolesIsRefused) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  const Eigen::RowVector4d G = control::placePoles(m.A, m.B, control::paperPoles());
  EXPECT_NO_THROW(control::verifyDesign(m.A, m.B, G, control::paperPoles(), "controller.poles"));
  // The same gains do not place other poles; gains off by 1 % do not place the paper's; NaN gains none.
  const std::vector<control::Pole> other{{-1, 0}, {-2, 0}, {-3, 0}, {-4, 0}};
  const std::pair<Eigen::RowVector4d, std::vector<control::Pole>> wrong[] = {
      {G, other}, {1.01 * G, control::paperPoles()}, {Eigen::RowVector4d(G(0), NAN, G(2), G(3)), control::paperPoles()}};
  for (const auto& [gains, asked] : wrong) {
    try {
      control::verifyDesign(m.A, m.B, gains, asked, "controller.poles");
      FAIL() << "accepted " << gains;
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().at(0).key, "controller.poles");
    }
  }
}

TEST(PolePlacement, PoleMismatchMatchesEachPoleToItsNearestPartner) {
  EXPECT_EQ(control::poleMismatch({{-1, 0}, {-2, 0}}, {{-2, 0}, {-1, 0}}), 0.0);
  EXPECT_NEAR(control::poleMismatch({{-1, 0}, {-2.2, 0}}, {{-2, 0}, {-1, 0}}), 0.1, 1e-12);
  EXPECT_TRUE(std::isinf(control::poleMismatch({{NAN, NAN}, {-2, 0}}, {{-2, 0}, {-1, 0}})));
}

TEST(PolePlacement, RejectsTheWrongNumberOfPoles) {
  const control::LinearPlanarModel m = control::linearizePlanarModel(paperParameters());
  EXPECT_THROW(control::placePoles(m.A, m.B, {{-1, 0}, {-2, 0}, {-3, 0}}), InputError);
}

TEST(PolePlacement, RejectsAnUncontrollableModel) {
  // Decouple the input from the pitch dynamics: B along a single eigenvector of A.
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  Eigen::Vector4d B(0, 0, 0, 1);
  A(2, 0) = 5;  // unstable pitch that B never reaches
  const control::Controllability c = control::checkControllability(A, B);
  EXPECT_FALSE(c.controllable);
  EXPECT_EQ(c.rank, 2);
  try {
    control::placePoles(A, B, control::paperPoles());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not controllable"), std::string::npos);
  }
}

TEST(PoleParsing, ReadsPairsComplexAndRealPoles) {
  const std::vector<control::Pole> p = control::parsePoles("-5±1.02i, -10+-2.03i");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], control::Pole(-5, 1.02));
  EXPECT_EQ(p[1], control::Pole(-5, -1.02));
  EXPECT_EQ(p[3], control::Pole(-10, -2.03));
  const std::vector<control::Pole> q = control::parsePoles("-1,-2.5e0,-3+2i,-3-2i");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[1], control::Pole(-2.5, 0));
  EXPECT_EQ(q[3], control::Pole(-3, -2));
}

TEST(PoleParsing, RejectsGarbageNamingTheKey) {
  // Numbers beyond a double once escaped as std::out_of_range; a very long item is refused before
  // the (recursive) regular expression sees it.
  const std::string longItem = "-" + std::string(5000, '1');
  for (const std::string& bad : {std::string(""), std::string("-5±"), std::string("abc"), std::string("-5,,-3"),
                                std::string("-5+2j2"), std::string("-1e999,-1,-2,-3"),
                                std::string("-5+1e400i,-5-1e400i,-1,-2"), longItem}) {
    try {
      control::parsePoles(bad, "--poles");
      FAIL() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().at(0).key, "--poles") << bad;
    }
  }
}

}  // namespace
}  // namespace ridersim
