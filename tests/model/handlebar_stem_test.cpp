// The adjustable handlebar stem (model/handlebar_stem.h) with the two shipped postures: every subject
// from 1.45 to 2.05 m reaches the grips within the stem range; the paper's posture keeps the paper's
// grips for the 1.75 m subject; the upright posture is upright.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "anthropometry/make_subject.h"
#include "anthropometry/scaling.h"
#include "core/diagnostics.h"
#include "core/paths.h"
#include "core/units.h"
#include "model/handlebar_stem.h"
#include "sim/model_builder.h"
#include "scenario/scenario_loader.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

using anthropometry::SegmentKind;
using anthropometry::SegmentSet;
using anthropometry::Sex;
using anthropometry::test::makeSubject;


vehicle::VehicleGeometry shippedGeometry() { return vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.geometry; }

driver::DriverPosture posture(const std::string& file) { return driver::loadDriverPosture(dataPath(file)); }

/// Forward lean of a segment in the stance frame [rad]: the angle of its y axis from vertical.
double lean(const driver::ReferencePose& pose, const SegmentSet& set, SegmentKind kind) {
  const SimTK::Vec3 y = pose.X_SB[set.indexOf(kind)].R().y();
  return std::atan2(y[0], y[1]);
}

/// Largest distance of a hand centre from its grip [m], in the vehicle frame.
double gripMiss(const model::HandlebarSetting& s, const vehicle::VehicleGeometry& g, const SegmentSet& set) {
  const std::array<SimTK::Vec3, 2> grips = model::gripStations(g, s.gripAboveAxle);
  double miss = 0;
  for (Side side : {Side::Left, Side::Right}) {
    const int hand = set.indexOf(SegmentKind::Hand, side);
    const SimTK::Vec3 centre = s.X_VS * (s.pose.X_SB[hand] * set.segments[hand].landmark("grip"));
    miss = std::max(miss, (centre - grips[sideIndex(side)]).norm());
  }
  return miss;
}

TEST(HandlebarStem, EverySubjectReachesTheGripsInBothPostures) {
  const vehicle::VehicleGeometry g = shippedGeometry();
  int built = 0;
  for (const std::string file : {"bodies/driver-posture.yaml", "bodies/driver-posture-upright.yaml"}) {
    const driver::DriverPosture p = posture(file);
    for (const std::string table : {"winter", "zatsiorsky", "deleva"})
      for (Sex sex : {Sex::Male, Sex::Female})
        for (double height : {1.45, 1.50, 1.75, 2.00, 2.05})
          for (double mass : {45.0, 70.0, 120.0}) {
            SegmentSet set;
            try {
              set = anthropometry::scale(makeSubject(height, mass, table, sex));
            } catch (const InputError&) {
              continue;  // a subject this table does not accept (zatsiorsky has no women)
            }
            const std::string what = file + " " + table + " " + anthropometry::sexName(sex) + " " +
                                     std::to_string(height) + " m " + std::to_string(mass) + " kg";
            model::HandlebarSetting s;
            ASSERT_NO_THROW(s = model::fitHandlebar(g, set, p)) << what;
            EXPECT_LT(gripMiss(s, g, set), 1e-3) << what;
            EXPECT_GE(s.gripAboveAxle, g.gripAboveAxleMin) << what;
            EXPECT_LE(s.gripAboveAxle, g.gripAboveAxleMax) << what;
            const double elbow = s.pose.elbowFlexion[0];
            if (p.handlebar.stem == driver::HandlebarRule::Stem::Fixed) {
              EXPECT_GE(elbow, p.handlebar.minElbowFlexion - 1e-6) << what;
              EXPECT_LE(elbow, p.handlebar.maxElbowFlexion + 1e-6) << what;
            }
            ++built;
          }
  }
  EXPECT_GE(built, 30);
}

TEST(HandlebarStem, UprightStemGivesTheTargetElbowFlexionInsideTheRange) {
  const vehicle::VehicleGeometry g = shippedGeometry();
  const driver::DriverPosture p = posture("bodies/driver-posture-upright.yaml");
  const model::HandlebarSetting s = model::fitHandlebar(g, anthropometry::scale(makeSubject(1.75, 70, "winter")), p);
  EXPECT_GT(s.gripAboveAxle, g.gripAboveAxleMin);
  EXPECT_LT(s.gripAboveAxle, g.gripAboveAxleMax);
  EXPECT_NEAR(s.pose.elbowFlexion[0], p.handlebar.elbowFlexion, 1e-6);
  EXPECT_NEAR(s.pose.elbowFlexion[1], p.handlebar.elbowFlexion, 1e-6);
}

TEST(HandlebarStem, PaperPostureKeepsThePapersGripsAndPoseFor175m) {
  const vehicle::VehicleGeometry g = shippedGeometry();
  ASSERT_DOUBLE_EQ(g.gripAboveAxle, 1.144);
  const driver::DriverPosture p = posture("bodies/driver-posture.yaml");
  const SegmentSet set = anthropometry::scale(makeSubject(1.75, 70, "winter"));
  const model::HandlebarSetting s = model::fitHandlebar(g, set, p);
  EXPECT_EQ(s.gripAboveAxle, 1.144);
  // The pose the model was built with before the stem existed: stance and arms for the fixed grips.
  const std::array<SimTK::Vec3, 2> grips = {SimTK::Vec3(g.gripForward, 1.144, -g.gripHalfSpacing),
                                            SimTK::Vec3(g.gripForward, 1.144, g.gripHalfSpacing)};
  const SimTK::Transform X_VS =
      driver::placeStanceForCom(set, p, SimTK::Transform(SimTK::Vec3(0, g.platformTopAboveAxle, 0)), grips, 0.0);
  const driver::ReferencePose old = driver::solveReferencePose(set, p, {~X_VS * grips[0], ~X_VS * grips[1]});
  EXPECT_EQ(s.X_VS.p(), X_VS.p());
  ASSERT_EQ(s.pose.X_SB.size(), old.X_SB.size());
  for (std::size_t i = 0; i < old.X_SB.size(); ++i) {
    EXPECT_EQ(s.pose.X_SB[i].p(), old.X_SB[i].p()) << set.segments[i].name();
    EXPECT_EQ(s.pose.X_SB[i].R().asMat33(), old.X_SB[i].R().asMat33()) << set.segments[i].name();
  }
}

TEST(HandlebarStem, PaperScenariosBuildWithThePapersGrips) {
  for (const char* name : {"A-setpoint-still-driver", "B-setpoint-moving-driver", "C-driver-setpoint",
                           "D-panic-crouch-safety", "E-turn"}) {
    const sim::BuiltModel m = sim::buildModel(scenario::loadScenario(dataPath(std::string("scenarios/") + name + ".yaml")).scenario);
    EXPECT_EQ(m.rig->vehicle().gripStation(ridersim::Side::Left)[1], 1.144) << name;
  }
  const sim::BuiltModel up = sim::buildModel(scenario::loadScenario(dataPath("scenarios/B-upright-moving-driver.yaml")).scenario);
  EXPECT_NE(up.rig->vehicle().gripStation(ridersim::Side::Left)[1], 1.144);
}

TEST(HandlebarStem, UprightPostureIsUpright) {
  const driver::DriverPosture p = posture("bodies/driver-posture-upright.yaml");
  EXPECT_GE(p.kneeFlexion, 10 * units::kDegree);
  EXPECT_LE(p.kneeFlexion, 20 * units::kDegree);
  const SegmentSet set = anthropometry::scale(makeSubject(1.75, 70, "winter"));
  const model::HandlebarSetting s = model::fitHandlebar(shippedGeometry(), set, p);
  EXPECT_LT(std::abs(lean(s.pose, set, SegmentKind::Torso)), 10 * units::kDegree);
  EXPECT_LT(std::abs(lean(s.pose, set, SegmentKind::Head)), 10 * units::kDegree);
  // Balanced over the feet: the whole-body COM between heel and toe, ahead of the ankles.
  const int foot = set.indexOf(SegmentKind::Foot, Side::Left);
  const SimTK::Vec3 ankle = s.pose.X_SB[foot].p();
  EXPECT_GT(s.pose.wholeBodyCom[0], ankle[0]);
  EXPECT_LT(s.pose.wholeBodyCom[0], ankle[0] + 0.12);
}

TEST(HandlebarStem, AFixedColumnKeepsTheNominalGripOrSaysItIsOutOfReach) {
  vehicle::VehicleGeometry g = shippedGeometry();
  g.gripAboveAxleMin = g.gripAboveAxleMax = g.gripAboveAxle;
  const driver::DriverPosture p = posture("bodies/driver-posture.yaml");
  const SegmentSet set = anthropometry::scale(makeSubject(1.75, 70, "winter"));
  EXPECT_EQ(model::fitHandlebar(g, set, p).gripAboveAxle, 1.144);
  g.gripForward = 1.5;  // a handlebar nobody reaches
  try {
    model::fitHandlebar(g, set, p);
    FAIL() << "reached a grip 1.5 m ahead of the axle";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().key, "handlebar");
    EXPECT_NE(std::string(e.what()).find("cannot reach the grips"), std::string::npos) << e.what();
  }
}

TEST(HandlebarStem, AnUncomfortableFixedGripMovesTheStemTheLeast) {
  const vehicle::VehicleGeometry g = shippedGeometry();
  driver::DriverPosture p = posture("bodies/driver-posture.yaml");
  const SegmentSet set = anthropometry::scale(makeSubject(1.75, 70, "winter"));
  // The 1.75 m subject's elbows flex about 97 deg at the paper's grips.
  p.handlebar.minElbowFlexion = 100 * units::kDegree;
  const model::HandlebarSetting higher = model::fitHandlebar(g, set, p);
  EXPECT_GT(higher.gripAboveAxle, 1.144);
  EXPECT_NEAR(higher.pose.elbowFlexion[0], 100 * units::kDegree, 1e-6);
  p.handlebar.minElbowFlexion = 0;
  p.handlebar.maxElbowFlexion = 90 * units::kDegree;
  const model::HandlebarSetting lower = model::fitHandlebar(g, set, p);
  EXPECT_LT(lower.gripAboveAxle, 1.144);
  EXPECT_NEAR(lower.pose.elbowFlexion[0], 90 * units::kDegree, 1e-6);
}

}  // namespace
}  // namespace ridersim
