// The load cells' reading against hand calculations of a force plate.
#include <gtest/gtest.h>

#include "interface/load_cells.h"

namespace ridersim::interface {
namespace {

using SimTK::Vec3;

TEST(LoadCells, AVerticalLoadPressesWhereItActs) {
  // 700 N straight down at (0.05, 0.03, -0.08) on the surface: the COP is that point.
  const Vec3 p(0.05, 0.03, -0.08);
  const LoadCellReading r = readLoadCell(p, Vec3(0), Vec3(0, -700, 0));
  EXPECT_NEAR(r.normal, 700, 1e-12);
  EXPECT_NEAR(r.shear.norm(), 0, 1e-12);
  EXPECT_NEAR(r.cop[0], 0.05, 1e-12);
  EXPECT_NEAR(r.cop[1], 0.0, 1e-12);
  EXPECT_NEAR(r.cop[2], -0.08, 1e-12);
}

TEST(LoadCells, AMomentMovesTheCentreOfPressure) {
  // 600 N down at the origin with a moment of -30 N·m about z (pushing the toes): the COP moves
  // forward by M/N = 0.05 m. A moment of +12 N·m about x moves it by 12/600 = 0.02 m to the right.
  const LoadCellReading r = readLoadCell(Vec3(0), Vec3(12, 0, -30), Vec3(0, -600, 0));
  EXPECT_NEAR(r.cop[0], 0.05, 1e-12);
  EXPECT_NEAR(r.cop[2], 0.02, 1e-12);
}

TEST(LoadCells, ShearAboveTheSurfaceShiftsTheCopAndTheFreeMomentIsAboutTheNormal) {
  // 500 N down and 100 N forward applied 0.04 m above the surface at x = 0: about the surface point
  // below, the forward force adds a moment -0.04·100 = -4 N·m about z, so the COP is 4/500 = 0.008 m
  // ahead. A 2 N·m twist about y is the free moment.
  const LoadCellReading r = readLoadCell(Vec3(0, 0.04, 0), Vec3(0, 2, 0), Vec3(100, -500, 0));
  EXPECT_NEAR(r.normal, 500, 1e-12);
  EXPECT_NEAR(r.shear[0], 100, 1e-12);
  EXPECT_NEAR(r.cop[0], 0.008, 1e-12);
  EXPECT_NEAR(r.freeMoment, 2.0, 1e-12);
  // Reconstruct the moment about the original point from the reading: it must be the input.
  const Vec3 c = r.cop, f(100, -500, 0);
  const Vec3 back = Vec3(0, r.freeMoment, 0) + (c - Vec3(0, 0.04, 0)) % f;
  EXPECT_NEAR((back - Vec3(0, 2, 0)).norm(), 0, 1e-12);
}

TEST(LoadCells, FeetAreClassifiedAsAForcePlateWouldSeeThem) {
  const SoleOutline sole{-0.13, 0.13, 0.08, 0.05};
  const double mu = 0.8;
  const auto classify = [&](Vec3 cop, Vec3 force) { return classifyFoot(readLoadCell(cop, Vec3(0), force), sole, mu); };
  EXPECT_TRUE(classify(Vec3(0, 0, 0.08), Vec3(0, -300, 0)).standing());
  const FootContact pulled = classify(Vec3(0, 0, 0.08), Vec3(0, 20, 0));  // the weld pulls the foot down
  EXPECT_TRUE(pulled.lifting && !pulled.tipping && !pulled.sliding);
  const FootContact onToe = classify(Vec3(0.2, 0, 0.08), Vec3(0, -300, 0));  // beyond the toe
  EXPECT_TRUE(onToe.tipping && !onToe.lifting && !onToe.sliding);
  EXPECT_TRUE(classify(Vec3(0, 0, 0.2), Vec3(0, -300, 0)).tipping);  // beyond the side
  const FootContact slides = classify(Vec3(0, 0, 0.08), Vec3(250, -300, 0));  // 250 > 0.8 * 300
  EXPECT_TRUE(slides.sliding && !slides.tipping && !slides.lifting);
  EXPECT_TRUE(classify(Vec3(0, 0, 0.08), Vec3(230, -300, 0)).standing());
  // On its toe and sliding at once (E's inner foot): both conditions, neither hiding the other.
  const FootContact both = classify(Vec3(0.2, 0, 0.08), Vec3(250, -300, 0));
  EXPECT_TRUE(both.tipping && both.sliding);
}

}  // namespace
}  // namespace ridersim::interface
