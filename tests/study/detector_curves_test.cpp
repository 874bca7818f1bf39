// The fire-rate curves of a study's report: for a threshold x, the share of a group's runs whose peak
// statistic is at least x (a detector fires exactly when x <= its peak). Checked against counting by
// hand on a small table, with ties, a run without a peak, and a failed run left out.

#include <gtest/gtest.h>

#include "study/detector_curves.h"

namespace ridersim::study {
namespace {

const std::vector<std::vector<std::string>> kTable{
    {"driver.motion", "status", "absolute_peak_N", "relative_peak_share_of_standing"},
    {"crouch.yaml", "complete", "200", "0.3"},
    {"crouch.yaml", "fell", "120", "0.2"},
    {"crouch.yaml", "complete", "120", "0.25"},
    {"crouch.yaml", "complete", "", ""},  // recorded no peak: never fires, but counts as a run
    {"still.yaml", "complete", "40", "0.05"},
    {"still.yaml", "failed", "500", "0.9"},  // failed: not counted at all
};

TEST(DetectorCurves, EachPointIsTheShareOfTheGroupsRunsWhosePeakIsAtLeastTheThreshold) {
  const std::vector<DetectorCurves> curves = detectorCurves(kTable, "driver.motion");
  ASSERT_EQ(curves.size(), 2u);  // absolute and relative; no rate column
  EXPECT_EQ(curves[0].detector, "absolute");
  EXPECT_EQ(curves[0].peakColumn, "absolute_peak_N");
  EXPECT_EQ(curves[0].unit, "N");
  EXPECT_EQ(curves[1].unit, "share_of_standing");
  ASSERT_EQ(curves[0].curves.size(), 2u);
  const FireRateCurve& crouch = curves[0].curves[0];
  EXPECT_EQ(crouch.group, "crouch.yaml");
  EXPECT_EQ(crouch.runs, 4u);
  // Peaks 120, 120, 200 of 4 runs: at 120 three fire, just above 120 one, just above 200 none.
  const std::vector<std::pair<double, double>> expected{{120, 0.75}, {120, 0.25}, {200, 0.25}, {200, 0.0}};
  EXPECT_EQ(crouch.points, expected);
  const FireRateCurve& still = curves[0].curves[1];
  EXPECT_EQ(still.runs, 1u);  // the failed run is left out
  EXPECT_EQ(still.points, (std::vector<std::pair<double, double>>{{40, 1.0}, {40, 0.0}}));
  EXPECT_DOUBLE_EQ(fireShare({120, 120, 200}, 4, 150), 0.25);
  EXPECT_DOUBLE_EQ(fireShare({120, 120, 200}, 4, 100), 0.75);
}

TEST(DetectorCurves, WithoutAGroupingColumnAllCountedRunsAreOneCurve) {
  const std::vector<DetectorCurves> curves = detectorCurves(kTable, "");
  ASSERT_EQ(curves[1].curves.size(), 1u);
  EXPECT_EQ(curves[1].curves[0].group, "all runs");
  EXPECT_EQ(curves[1].curves[0].runs, 5u);
  // Relative peaks 0.3, 0.2, 0.25, 0.05 of 5 runs: at 0.2 three fire.
  EXPECT_DOUBLE_EQ(curves[1].curves[0].points[2].second, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(curves[1].curves[0].points[2].first, 0.2);
}

}  // namespace
}  // namespace ridersim::study
