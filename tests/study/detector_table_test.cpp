// The detectors judged over studies (`ridersim detectors`): counted by hand on small normal-riding and
// panic tables, with a trip before the panic (counted apart, not as a miss), a light rider's miss, a run without
// a peak, a failed run left out, and a detector one table lacks.

#include <gtest/gtest.h>

#include "report/csv_table.h"
#include "study/detector_table.h"

namespace ridersim::study {
namespace {

const SweepTable kNormalB{
    {"status", "driver_mass_kg", "absolute_peak_N", "absolute_would_fire_time_s", "relative_peak_share_of_standing",
     "relative_would_fire_time_s"},
    {"complete", "70", "116", "", "0.088", ""},
    {"complete", "90", "160", "5.5", "0.07", ""},   // the absolute detector's false alarm
    {"failed", "80", "900", "1.0", "0.9", "1.0"},   // failed: left out
};
const SweepTable kNormalE{  // a study without the relative detector's columns
    {"status", "driver_mass_kg", "absolute_peak_N", "absolute_would_fire_time_s"},
    {"complete", "60", "81", ""},
};
const SweepTable kPanic{
    {"status", "driver_mass_kg", "absolute_peak_N", "absolute_would_fire_time_s", "relative_peak_share_of_standing",
     "relative_would_fire_time_s"},
    {"complete", "80", "400", "3.25", "0.40", "3.20"},  // detected, 0.25 s and 0.20 s after the panic's start
    {"complete", "50", "140", "", "0.30", "3.35"},      // light: absolute misses, relative detects (0.35 s)
    {"fell", "70", "300", "2.05", "0.25", "3.18"},      // absolute trips before the panic: early and a miss
    {"complete", "45", "", "", "", ""},                 // light, no peak: both miss
};

TEST(DetectorTable, CountsFalseAlarmsEarlyTripsMissesAndDelaysByHand) {
  const DetectorTableSpec spec{3.0, 55.0};
  const std::vector<DetectorRow> rows = detectorTable({{kNormalB, kNormalE}, {kPanic}, {}}, spec);
  ASSERT_EQ(rows.size(), 2u);  // no rate column anywhere
  const DetectorRow& a = rows[0];
  EXPECT_EQ(a.detector, "absolute");
  EXPECT_EQ(a.unit, "N");
  EXPECT_EQ(a.falseAlarms.n, 1u);
  EXPECT_EQ(a.falseAlarms.of, 3u);  // two of B (one failed left out), one of E
  EXPECT_EQ(a.firedBeforePanic.n, 1u);
  EXPECT_EQ(a.misses.n, 2u);  // the light rider, the run without a peak (the early trip is counted apart)
  EXPECT_EQ(a.misses.of, 4u);
  EXPECT_EQ(a.lightMisses.n, 2u);
  EXPECT_EQ(a.lightMisses.of, 2u);
  EXPECT_NEAR(*a.minDelay, 0.25, 1e-12);
  EXPECT_NEAR(*a.maxDelay, 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(*a.largestNormal, 160);
  EXPECT_DOUBLE_EQ(*a.smallestPanic, 140);
  const DetectorRow& r = rows[1];
  EXPECT_EQ(r.detector, "relative");
  EXPECT_EQ(r.falseAlarms.n, 0u);
  EXPECT_EQ(r.falseAlarms.of, 2u);  // E did not record it
  EXPECT_EQ(r.firedBeforePanic.n, 0u);
  EXPECT_EQ(r.misses.n, 1u);
  EXPECT_EQ(r.lightMisses.n, 1u);
  EXPECT_NEAR(*r.minDelay, 0.18, 1e-12);
  EXPECT_NEAR(*r.maxDelay, 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(*r.largestNormal, 0.088);
  const std::string md = detectorTableMarkdown(rows, spec);
  EXPECT_NE(md.find("| absolute | 1/3 | 1/4 | 2/4 | 2/2 | 0.25–0.25 s | 160 N | 140 N |"), std::string::npos) << md;
  EXPECT_NE(md.find("| relative | 0/2 | 0/4 | 1/4 | 1/2 | 0.18–0.35 s | 0.088 | 0.250 |"), std::string::npos) << md;
}

// A light riders' study counts in their misses only: not in the panic runs or the delays.
TEST(DetectorTable, ALightRidersStudyCountsInTheirMissesOnly) {
  const SweepTable light{{"status", "driver_mass_kg", "absolute_peak_N", "absolute_would_fire_time_s"},
                         {"complete", "44", "120", ""},
                         {"complete", "48", "170", "3.9"},
                         {"complete", "60", "100", ""}};  // not light: not counted anywhere
  const std::vector<DetectorRow> rows = detectorTable({{kNormalE}, {kPanic}, {light}}, DetectorTableSpec{3.0, 55.0});
  ASSERT_FALSE(rows.empty());
  const DetectorRow& a = rows[0];
  EXPECT_EQ(a.misses.n, 2u);
  EXPECT_EQ(a.misses.of, 4u);
  EXPECT_EQ(a.lightMisses.n, 3u);  // the panic study's two, the light study's 44 kg rider
  EXPECT_EQ(a.lightMisses.of, 4u);
  EXPECT_NEAR(*a.maxDelay, 0.25, 1e-12);  // the light study's 0.9 s is not a delay of the population
}

TEST(CsvTable, ReadsQuotedCellsWithCommasLineBreaksAndDoubledQuotes) {
  const auto rows = report::parseCsv("run,status,message\r\n0,failed,\"bad, \"\"very\"\"\nbad\"\n1,complete,\n");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "status", "message"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "failed", "bad, \"very\"\nbad"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"1", "complete", ""}));
  EXPECT_EQ(report::parseCsv("a,b").size(), 1u);  // no final line break
}

}  // namespace
}  // namespace ridersim::study
