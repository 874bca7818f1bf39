// The reference posture on the vehicle against the paper's Table III: segment COM heights within
// 10 %, whole-body COM height within 2 cm, hands on the grips, feet flat.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "anthropometry/make_subject.h"
#include "anthropometry/scaling.h"
#include "core/paths.h"
#include "driver/reference_pose.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::driver {
namespace {

using anthropometry::Segment;
using anthropometry::SegmentSet;

/// Table III's COM heights [m above the wheel axle].
const std::map<std::string, double> kTableIIIHeight = {
    {"Neck", 1.389},      {"Head", 1.492},       {"L_Hand", 1.144},     {"R_Hand", 1.144},
    {"L_Forearm", 1.064}, {"R_Forearm", 1.064},  {"L_UpperArm", 1.163}, {"R_UpperArm", 1.163},
    {"L_Thigh", 0.752},   {"R_Thigh", 0.752},    {"L_Calf", 0.401},     {"R_Calf", 0.401},
    {"L_Foot", 0.124},    {"R_Foot", 0.124},     {"Torso", 1.163},      {"Pelvis", 0.950}};

struct OnVehicle {
  SimTK::Transform X_VS;  ///< stance in the vehicle frame (origin on the axle)
  ReferencePose pose;
  std::array<SimTK::Vec3, 2> grips;
};

OnVehicle standOnVehicle(const SegmentSet& set) {
  const vehicle::VehicleGeometry g = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.geometry;
  const DriverPosture posture = loadDriverPosture(dataPath("bodies/driver-posture.yaml"));
  OnVehicle v;
  v.grips = {SimTK::Vec3(g.gripForward, g.gripAboveAxle, -g.gripHalfSpacing),
             SimTK::Vec3(g.gripForward, g.gripAboveAxle, g.gripHalfSpacing)};
  v.X_VS = placeStanceForCom(set, posture, SimTK::Transform(SimTK::Vec3(0, g.platformTopAboveAxle, 0)),
                             v.grips, 0.0);
  v.pose = solveReferencePose(set, posture, {~v.X_VS * v.grips[0], ~v.X_VS * v.grips[1]});
  return v;
}

TEST(ReferencePose, A175mDriverOfEveryTableMatchesTableIIIHeights) {
  using anthropometry::test::makeSubject;
  for (const auto& subject : {makeSubject(1.75, 70, "winter"), makeSubject(1.75, 70, "deleva"),
                              makeSubject(1.75, 70, "zatsiorsky"), makeSubject(0, 0, "paper")}) {
    const SegmentSet set = anthropometry::scale(subject);
    const OnVehicle v = standOnVehicle(set);
    for (std::size_t i = 0; i < set.segments.size(); ++i) {
      const double height = (v.X_VS * v.pose.comOf(set, static_cast<int>(i)))[1];
      const double paper = kTableIIIHeight.at(set.segments[i].name());
      EXPECT_NEAR(height, paper, 0.10 * paper) << subject.table << " " << set.segments[i].name();
    }
    const SimTK::Vec3 com = v.X_VS * v.pose.wholeBodyCom;
    EXPECT_NEAR(com[1], 0.971, 0.02) << subject.table;
    EXPECT_NEAR(com[0], 0.0, 1e-9) << subject.table;  // over the axle
    EXPECT_NEAR(com[2], 0.0, 1e-12) << subject.table;
  }
}

TEST(ReferencePose, HandsAreOnTheGripsAndFeetFlatOnThePlatform) {
  const SegmentSet set = anthropometry::scale(anthropometry::test::makeSubject(1.62, 55, "deleva",
                                                                              anthropometry::Sex::Female));
  const OnVehicle v = standOnVehicle(set);
  for (Side side : kBothSides) {
    const int hand = set.indexOf(anthropometry::SegmentKind::Hand, side);
    const SimTK::Vec3 grip = v.X_VS * (v.pose.X_SB[hand] * set.segments[hand].landmark("grip"));
    EXPECT_LT((grip - v.grips[sideIndex(side)]).norm(), 1e-12);
    const int foot = set.indexOf(anthropometry::SegmentKind::Foot, side);
    const Segment& f = set.segments[foot];
    for (const char* mark : {"sole_centre"}) {
      EXPECT_NEAR((v.pose.X_SB[foot] * f.landmark(mark))[1], 0.0, 1e-12);
    }
    EXPECT_LT(std::abs(v.pose.X_SB[foot].R().convertRotationToAngleAxis()[0]), 1e-15);
    // Each arm's segments chain: forearm starts at the elbow, hand at the wrist.
    const int upper = set.indexOf(anthropometry::SegmentKind::UpperArm, side),
              fore = set.indexOf(anthropometry::SegmentKind::Forearm, side);
    EXPECT_LT((v.pose.X_SB[upper] * set.segments[upper].distal - v.pose.X_SB[fore].p()).norm(), 1e-12);
    EXPECT_LT((v.pose.X_SB[fore] * set.segments[fore].distal - v.pose.X_SB[hand].p()).norm(), 1e-12);
    EXPECT_GT(v.pose.elbowFlexion[sideIndex(side)], 0.0);
  }
  EXPECT_NEAR(v.pose.elbowFlexion[0], v.pose.elbowFlexion[1], 1e-12);
}

TEST(ReferencePose, GripsOutOfReachAreAnInputError) {
  const SegmentSet set = anthropometry::scale(anthropometry::test::makeSubject(1.75, 70, "winter"));
  const DriverPosture posture = loadDriverPosture(dataPath("bodies/driver-posture.yaml"));
  EXPECT_THROW(solveReferencePose(set, posture, {SimTK::Vec3(1.5, 1.0, -0.2), SimTK::Vec3(1.5, 1.0, 0.2)}),
               InputError);
}

TEST(ReferencePose, PostureFileErrorsNameTheKey) {
  try {
    parseDriverPosture("ankle_dorsiflexion_deg: 15\nknee_flexion_deg: -5\nhip_flexion_deg: 30\n"
                       "lumbar_flexion_deg: 30\nneck_flexion_deg: 0\nhead_flexion_deg: 0\n"
                       "elbow_direction: [0, -1]\n",
                       "posture.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string text = e.what();
    std::string all;
    for (const Diagnostic& d : e.diagnostics()) all += d.format() + "\n";
    EXPECT_NE(all.find("knee_flexion_deg: expected a number in [0, 150]"), std::string::npos) << all;
    EXPECT_NE(all.find("elbow_direction: expected a list of 3 numbers"), std::string::npos) << all;
  }
}

}  // namespace
}  // namespace ridersim::driver
