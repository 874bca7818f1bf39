// The passive joints scaled to the subject's build (PassiveJointParameters::forSubject): checked
// against the scaled segments themselves, not against the formula. For subjects far from the
// reference, the lumbar joint's stiffness must stay the same multiple of the gravitational stiffness
// of the body above it (its weight times the height of its COM over the joint), and its damping ratio
// (damping over 2·sqrt(stiffness·inertia about the joint)) must stay that of the reference adult.

#include <gtest/gtest.h>

#include <cmath>

#include "anthropometry/scaling.h"
#include "anthropometry/standing_posture.h"
#include "driver/driver_posture.h"
#include "core/paths.h"

namespace ridersim::driver {
namespace {

using anthropometry::SegmentKind;

/// Weight·height and inertia about the lumbar joint (z: the sagittal-plane axis) of everything the
/// lumbar joint carries: torso, neck, head and both arms, standing upright.
struct UpperBody {
  double gravitationalStiffness = 0;  ///< m·g·d [N·m/rad]
  double inertia = 0;                 ///< about the lumbar joint [kg·m²]
};

UpperBody upperBody(const anthropometry::Subject& subject) {
  const anthropometry::SegmentSet set = anthropometry::scale(subject);
  const std::vector<SimTK::Vec3> origins = anthropometry::uprightOrigins(set);
  const std::vector<SimTK::Vec3> coms = anthropometry::uprightComs(set);
  const SimTK::Vec3 lumbar = origins[set.indexOf(SegmentKind::Torso)];
  const double g = 9.81;
  UpperBody out;
  double mass = 0, moment = 0;
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const anthropometry::Segment& s = set.segments[i];
    const bool carried = s.kind != SegmentKind::Pelvis && s.kind != SegmentKind::Thigh &&
                         s.kind != SegmentKind::Calf && s.kind != SegmentKind::Foot;
    if (!carried) continue;
    const SimTK::Vec3 r = coms[i] - lumbar;
    mass += s.mass;
    moment += s.mass * r[1];
    out.inertia += s.inertia[2] + s.mass * (r[0] * r[0] + r[1] * r[1]);
  }
  out.gravitationalStiffness = g * moment;
  EXPECT_GT(mass, 0.4 * subject.mass);
  return out;
}

anthropometry::Subject subject(double mass, double height) {
  anthropometry::Subject s;
  s.mass = mass;
  s.height = height;
  return s;
}

PassiveJointParameters shippedJoints() {
  return loadPassiveJoints(dataPath("bodies/driver-joints.yaml"));
}

TEST(PassiveJointScaling, TheReferenceAdultGetsTheFilesValues) {
  const PassiveJointParameters file = shippedJoints();
  ASSERT_TRUE(file.reference.has_value());
  const PassiveJointParameters same = file.forSubject(file.reference->bodyMass, file.reference->bodyHeight);
  for (const auto& [kind, spec] : file.joints) {
    EXPECT_EQ(same.at(kind).stiffness, spec.stiffness);
    EXPECT_EQ(same.at(kind).damping, spec.damping);
  }
  EXPECT_EQ(file.stiffnessFactorFor(file.reference->bodyMass, file.reference->bodyHeight), 1.0);
}

TEST(PassiveJointScaling, LumbarStiffnessKeepsItsShareOfTheGravitationalStiffnessAndItsDampingRatio) {
  const PassiveJointParameters file = shippedJoints();
  const anthropometry::Subject reference = subject(file.reference->bodyMass, file.reference->bodyHeight);
  const UpperBody ref = upperBody(reference);
  const PassiveJointSpec& refLumbar = file.at(JointKind::Lumbar);
  // The sagittal axis (z) is the one the upper body's weight loads.
  const double refShare = refLumbar.stiffness[2] / ref.gravitationalStiffness;
  const double refZeta = refLumbar.damping[2] / (2 * std::sqrt(refLumbar.stiffness[2] * ref.inertia));
  // The heaviest and lightest riders of the shipped populations, and a tall thin one.
  for (const auto& [mass, height] : {std::pair{145.0, 1.64}, {138.0, 1.93}, {45.0, 1.55}, {60.0, 1.95}}) {
    SCOPED_TRACE(testing::Message() << mass << " kg, " << height << " m");
    const UpperBody body = upperBody(subject(mass, height));
    const PassiveJointParameters scaled = file.forSubject(mass, height);
    const PassiveJointSpec& lumbar = scaled.at(JointKind::Lumbar);
    // Unscaled, the share would move by the ratio of the gravitational stiffnesses (up to 2x here).
    EXPECT_NEAR(lumbar.stiffness[2] / body.gravitationalStiffness / refShare, 1.0, 0.06);
    EXPECT_NEAR(lumbar.damping[2] / (2 * std::sqrt(lumbar.stiffness[2] * body.inertia)) / refZeta, 1.0, 0.06);
    EXPECT_NEAR(file.stiffnessFactorFor(mass, height),
                lumbar.stiffness[2] / refLumbar.stiffness[2], 1e-12);
  }
}

TEST(PassiveJointScaling, AFileWithoutAReferenceHoldsForEverySubject) {
  PassiveJointParameters file = shippedJoints();
  file.reference.reset();
  const PassiveJointParameters heavy = file.forSubject(140, 1.9);
  for (const auto& [kind, spec] : file.joints) EXPECT_EQ(heavy.at(kind).stiffness, spec.stiffness);
  EXPECT_EQ(file.stiffnessFactorFor(140, 1.9), 1.0);
}

TEST(PassiveJointScaling, AReferenceOutsideHumanRangeIsRefusedAtItsKey) {
  const std::string text =
      "reference_subject: {body_mass_kg: 0, body_height_m: 1.75}\n"
      "ankle: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "lumbar: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "neck: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "head: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "shoulder: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "wrist: {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n"
      "postural_control: {hand_load_time_constant_s: 1}\n";
  try {
    parsePassiveJoints(text, "joints.yaml");
    FAIL() << "a zero reference mass was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].key, "reference_subject.body_mass_kg");
    EXPECT_EQ(e.diagnostics()[0].file, "joints.yaml");
  }
}

}  // namespace
}  // namespace ridersim::driver
