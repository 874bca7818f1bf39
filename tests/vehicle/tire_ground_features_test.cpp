// TireForce on the ground features of a type-approval track (ground/ground_spec.h): one wheel body at
// rest, upright, its spin axis the body's z (heading +x), on a kerb whose edge is at an angle to the
// path and on a ramp, against what the geometry says by hand:
// - the wheel plane z = z_c cuts a kerb at angle a where its line crosses z_c, at x0 + z_c·tan(a): the
//   section is the perpendicular kerb's through that point, so the overlap, the deflection and the
//   force's vertical and along-path parts are that kerb's; only the corner's push turns, to be
//   perpendicular to the edge (F_z = -tan(a)·F_x: the corner, seen from the disk, is that line);
// - on a ramp the contact is the ramp plane's: its normal leans by the ramp's angle, across the
//   edges, and the load is the flat-ground law at the distance from the plane.
// - on the one-sided drop the right wheel stands on the dip's bottom and the left on the road, each
//   with the flat law, and the right meets the far rim's face;
// - a wheel rolled and nearly parallel to that rim, standing on the road beside it, gets the road's
//   flat law: the rim's wall, between the dip's bottom and the road, lies outside the disk.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "core/paths.h"
#include "core/simbody.h"
#include "ground/ground_loader.h"
#include "vehicle/tire_force.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

/// The shipped vehicle's wheel and default tire set.
const vehicle::VehicleSpec& shippedWheels() {
  static const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  return spec;
}

const double kFeatureWheelRadius = shippedWheels().wheel.radius;  // [m]

vehicle::TireLaw featureTireLaw() { return vehicle::TireLaw(shippedWheels().defaultTire(), kFeatureWheelRadius); }

/// One free wheel on a ground file's text, upright and at rest wherever it is put.
struct WheelOnFeature {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free wheel;
  vehicle::TireForce tire;
  SimTK::State state;

  explicit WheelOnFeature(const std::string& groundText) : WheelOnFeature(ground::parseGround(groundText, "g.yaml")) {}
  explicit WheelOnFeature(const ground::GroundSpec& spec) {
    const SimTK::Body::Rigid body(SimTK::MassProperties(10, SimTK::Vec3(0), SimTK::Inertia(0.1, 0.1, 0.2)));
    wheel = SimTK::MobilizedBody::Free(matter.Ground(), body);
    tire = vehicle::TireForce(forces, wheel, featureTireLaw(), 1,
                              std::make_shared<const ground::GroundProfile>(spec));
    system.realizeTopology();
    state = system.getDefaultState();
  }

  /// The single contact with the wheel's centre at C.
  vehicle::TireContact contactAt(const SimTK::Vec3& C) {
    wheel.setQToFitTranslation(state, C);
    system.realize(state, SimTK::Stage::Velocity);
    const std::vector<vehicle::TireContact> contacts = tire.contacts(state);
    EXPECT_EQ(contacts.size(), 1u);
    return contacts.empty() ? vehicle::TireContact{} : contacts.front();
  }
};

std::string kerbText(double x0, double angleDeg) {
  // fmt's shortest form reads back as the same double: the two kerbs' corners coincide exactly.
  return fmt::format("features: [{{shape: step, x_m: {}, height_m: 0.03, angle_deg: {}}}]", x0, angleDeg);
}

TEST(TireOnGroundFeatures, AnAngledKerbsCornerIsWhereItsLineCrossesTheWheelPlaneAndPushesAcrossTheEdge) {
  // The centre 1 mm below a radius, the corner 0.1 m ahead in its plane: on the road and on the corner.
  for (double angleDeg : {45.0, -30.0}) {
    const double tanA = std::tan(angleDeg * SimTK::Pi / 180);
    WheelOnFeature angled(kerbText(3, angleDeg));
    for (double z : {-0.26, 0.0, 0.26}) {
      SCOPED_TRACE(::testing::Message() << angleDeg << "° at z " << z);
      const double corner = 3 + z * tanA;  // where the edge crosses this wheel's plane
      const SimTK::Vec3 C(corner - 0.1, kFeatureWheelRadius - 0.001, z);
      const vehicle::TireContact a = angled.contactAt(C);
      WheelOnFeature across(kerbText(corner, 0));
      const vehicle::TireContact p = across.contactAt(C);
      ASSERT_TRUE(a.touching && a.edge);
      // The same section: the same overlap and deflection, the corner's share at the crossing.
      EXPECT_NEAR(a.deflection, p.deflection, 1e-12);
      bool cornerShare = false;
      for (const vehicle::NormalLoadShare& load : a.normalLoads)
        cornerShare = cornerShare || (std::abs(load.point[0] - corner) < 1e-12 && load.share[0] < 0);
      EXPECT_TRUE(cornerShare) << "no share of the load at the corner x = " << corner;
      // The same vertical and along-path push; sideways, the corner's push turned perpendicular to
      // the edge, whose direction in the ground plane is (sin a, cos a).
      const SimTK::Vec3 fa = a.normalForce * a.normal, fp = p.normalForce * p.normal;
      EXPECT_GT(fp[1], 0);
      EXPECT_LT(fp[0], -1);  // the corner pushes the wheel back
      EXPECT_NEAR(fa[0], fp[0], 1e-9 * fp.norm());
      EXPECT_NEAR(fa[1], fp[1], 1e-9 * fp.norm());
      EXPECT_NEAR(fp[2], 0, 1e-12);
      EXPECT_NEAR(fa[2], -tanA * fa[0], 1e-9 * fp.norm());
    }
  }
}

TEST(TireOnGroundFeatures, OnARampTheNormalLeansByTheRampAngleAndTheLoadIsTheFlatLaws) {
  // A 15 cm step with a 30° ramp (run 0.26 m): a wheel touching it half-way up has the ramp's foot
  // inside its reach (the section has a kink there), its top beyond.
  const double ramp = 30 * SimTK::Pi / 180, deflection = 5e-4;
  const vehicle::TireLaw law = featureTireLaw();
  {
    WheelOnFeature w("features: [{shape: step, x_m: 3, height_m: 0.15, ramp_deg: 30}]");
    const SimTK::Vec3 n(-std::sin(ramp), std::cos(ramp), 0);
    const SimTK::Vec3 touch(3 + 0.13, 0.13 * std::tan(ramp), 0.26);  // half-way up
    const vehicle::TireContact c = w.contactAt(touch + (kFeatureWheelRadius - deflection) * n);
    ASSERT_TRUE(c.touching);
    EXPECT_FALSE(c.edge);  // a ramp's foot is no sharp edge
    EXPECT_NEAR(std::acos(SimTK::dot(c.normal, SimTK::Vec3(0, 1, 0))), ramp, 1e-12);
    EXPECT_NEAR((c.normal - n).norm(), 0, 1e-12);
    EXPECT_NEAR(c.deflection, deflection, 1e-12);
    EXPECT_NEAR(c.normalForce, law.normalForce(deflection, 0), 1e-8 * c.normalForce);
  }
  {
    // The same ramp with its edges at 40° to the across-path direction: the normal leans 30°, back
    // across the edges, (-cos 40°, ·, sin 40°)·sin 30°. The wheel plane z = 0.26 cuts the ramp plane in
    // a line of slope tan(30°)·cos(40°); the centre is put R - d from it in that plane.
    const double angle = 40 * SimTK::Pi / 180, z = 0.26;
    WheelOnFeature w("features: [{shape: step, x_m: 3, height_m: 0.15, angle_deg: 40, ramp_deg: 30}]");
    const SimTK::Vec3 n(-std::cos(angle) * std::sin(ramp), std::cos(ramp), std::sin(angle) * std::sin(ramp));
    const double slope = std::tan(ramp) * std::cos(angle), foot = 3 + z * std::tan(angle);
    const double along = 0.13 / std::cos(angle);  // half-way up, along x
    const SimTK::Vec3 touch(foot + along, slope * along, z);
    const SimTK::Vec3 inPlane = SimTK::Vec3(-slope, 1, 0) / std::sqrt(1 + slope * slope);
    const vehicle::TireContact c = w.contactAt(touch + (kFeatureWheelRadius - deflection) * inPlane);
    ASSERT_TRUE(c.touching);
    EXPECT_NEAR(std::acos(c.normal[1]), ramp, 1e-12);
    EXPECT_NEAR((c.normal - n).norm(), 0, 1e-12);
    EXPECT_NEAR(c.deflection, deflection, 1e-12);  // in the wheel plane, as it was put
  }
}

TEST(TireOnGroundFeatures, OnTheOneSidedDropTheRightWheelStandsOnItsBottomAndTheLeftOnTheRoad) {
  // bodies/grounds/homologation-one-side-drop-10cm.yaml: 10 cm deep under z >= 0 from x = 4 m to 5 m.
  WheelOnFeature w(ground::loadGround(dataPath("bodies/grounds/homologation-one-side-drop-10cm.yaml")));
  const vehicle::TireLaw law = featureTireLaw();
  const double deflection = 0.004;
  // The right wheel in the middle of the dip, 4 mm into its bottom: the flat law there, nothing of the
  // rims 0.5 m away.
  const vehicle::TireContact right = w.contactAt(SimTK::Vec3(4.5, -0.10 + kFeatureWheelRadius - deflection, 0.26));
  EXPECT_FALSE(right.edge);
  EXPECT_NEAR(right.deflection, deflection, 1e-12);
  EXPECT_NEAR(right.normalForce, law.normalForce(deflection, 0), 1e-9 * right.normalForce);
  // The left wheel beside it stands on the road.
  const vehicle::TireContact left = w.contactAt(SimTK::Vec3(4.5, kFeatureWheelRadius - deflection, -0.26));
  EXPECT_NEAR(left.deflection, deflection, 1e-12);
  // The right wheel at the dip's far rim: it meets the 10 cm face, pushed back and up.
  const vehicle::TireContact rim = w.contactAt(SimTK::Vec3(4.9, -0.10 + kFeatureWheelRadius - deflection, 0.26));
  EXPECT_TRUE(rim.edge);
  EXPECT_LT(rim.normal[0], 0);
  EXPECT_GT(rim.normalForce, right.normalForce);
}

TEST(TireOnGroundFeatures, AWheelAlongTheDropsFarRimStandsOnTheRoadBesideIt) {
  // The one-sided drop's right wheel once the vehicle has fallen across the far rim (x = 5 m): its
  // plane 0.5° from the rim's (heading nearly +z), rolled 3.2°, the centre 2 mm short of the rim.
  // The face's line crosses the centre's height inside the disk (s0 = 0.218 m < R), but along its
  // lean (m·up / m·heading = -6.2) the wall, between the dip's bottom and the road, is 1.1-1.4 m
  // behind the centre: the disk's lower part, where it touches, is all on the road. By hand: the
  // lowest rim point is R·sqrt(1 - a_y²) below the centre (a the spin axis), so the deflection into
  // the road is d = R·sqrt(1 - a_y²) - C_y, and the load the flat law's at d, on the road's normal
  // (the section's height gradient 1/(up·n) = 1/sqrt(1 - a_y²) scales it: a tilted disk's section
  // of the road). Before the fix the break was moved into the patch and, at rest, the contact read
  // 561 kN, 231 times the flat law's 2.43 kN, pushing the wheel along -x.
  WheelOnFeature w(ground::loadGround(dataPath("bodies/grounds/homologation-one-side-drop-10cm.yaml")));
  const vehicle::TireLaw law = featureTireLaw();
  const SimTK::Vec3 axis(-0.9984, -0.0560, 0.0091);
  const SimTK::Vec3 C(4.99802, 0.21025, 0.14101);
  const SimTK::Rotation R(SimTK::UnitVec3(axis), SimTK::ZAxis, SimTK::Vec3(0, 1, 0), SimTK::YAxis);
  w.wheel.setQToFitTransform(w.state, SimTK::Transform(R, C));
  w.system.realize(w.state, SimTK::Stage::Velocity);
  const std::vector<vehicle::TireContact> contacts = w.tire.contacts(w.state);
  ASSERT_EQ(contacts.size(), 1u);
  const vehicle::TireContact& c = contacts.front();
  const double ay = SimTK::UnitVec3(axis)[1];
  const double d = kFeatureWheelRadius * std::sqrt(1 - ay * ay) - C[1];
  EXPECT_NEAR(d, 0.0094, 0.0001);
  EXPECT_NEAR(c.deflection, d, 1e-4);
  EXPECT_GT(c.normal[1], 0.999);
  const double flat = law.normalForce(d, 0) / std::sqrt(1 - ay * ay);
  EXPECT_NEAR(c.normalForce, flat, 0.01 * flat);
}

}  // namespace
}  // namespace ridersim
