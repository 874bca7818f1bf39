#pragma once
// The tire of one wheel on the ground (ground/ground_profile.h; flat: the plane y = 0 of Ground) as a
// Simbody force element, using TireLaw (tire_law.h) for the paper's eqs. 1-7.
//
// Contact geometry, all in Ground, for a surface with unit normal n through a point G: the wheel's
// spin axis is a (the wheel body's z axis); the lowest point of its undeformed rim toward the surface
// is P = C + R·d with d = unit(-n + (a·n)·a) (-n projected into the wheel plane). The deflection is
// d = (G - P)·n. The contact point Q is P lifted onto the surface (Q = P + d·n), a point of the wheel
// body; all forces act on the wheel there. The heading is e_x = unit(n × a) (forward for a wheel whose
// axis points right) and the lateral axis e_y = e_x × n. Slip speeds are the velocity of the wheel's
// material point at Q along e_x (v_sx) and e_y, so the effective rolling radius is the loaded one, R - d.
// The forward speed in the slip angle is the wheel centre's velocity along e_x. The rolling surface
// speed w is the wheel's absolute spin about -a times R. On flat ground n = Y and G is below C.
// Where a wheel touches the ground:
// - on the smooth ground (flat, grades, cross slope, bumps): n and G from its tangent plane at P (found
//   in two fixed-point passes, since P depends on n);
// - with a sharp edge (kerb corner, pothole rim) within a wheel radius of its centre: one enveloping
//   contact from the overlap of the wheel disk with the ground's section by the wheel plane
//   (tire_envelope.h): the deflection is the flat-ground one of the same overlap, n the effective
//   road plane's normal (perpendicular to the chord between where the ground enters and leaves the
//   disk), Q on the line through the centre along n at the loaded radius, and the law's force scaled
//   so that it is the gradient of the spring's energy. Before the corner reaches the disk it is the
//   smooth ground's contact exactly.
// The two measure the deflection alike for a wheel upright on the surface. For a wheel tilted by an
// angle psi against the surface's normal, the smooth contact measures it along the normal and the
// enveloping one in the wheel plane, cos(psi) apart, so the force steps by that where an edge comes
// within a radius: 1e-6 for a vehicle on both wheels (its axle stays parallel to the ground), 1 % for
// a wheel tilted 6° (tests/model/ground_contact_test.cpp keeps its frictionless vehicle off a step it
// would reach sliding sideways and tilted).
// The contact's friction uses the friction zone's mu at Q.
// A brush tire set (TireModel::Brush, tire_brush.h) makes F_x and F_y from the contact patch's
// deflection (z_x, z_y), two auxiliary continuous states of this element (Simbody z), whose rates it
// sets from the slip velocity and the wheel centre's forward speed whenever it computes its force; the
// vertical spring and the rolling resistance stay the paper's. A wheel off the ground lets its
// deflection relax within 10 ms.

#include <memory>
#include <vector>

#include "core/simbody.h"
#include "ground/ground_profile.h"
#include "vehicle/tire_brush.h"
#include "vehicle/tire_law.h"

namespace ridersim::vehicle {

/// A share of a contact's normal force acting at its own point (enveloping an edge, tire_envelope.h).
struct NormalLoadShare {
  SimTK::Vec3 point{0};  ///< on the ground's section, in the wheel plane [m, Ground]
  SimTK::Vec3 share{0};  ///< force there per newton of normalForce [-, Ground]; the shares sum to `normal`
};

/// What the tire does at one instant: kinematics and the forces it applies to the wheel.
struct TireContact {
  bool touching = false;
  SimTK::Vec3 point{0};            ///< Q, on the ground [m, Ground]
  SimTK::Vec3 normal{0, 1, 0};     ///< n, the surface's (or the edge's) push direction [Ground]
  bool edge = false;               ///< enveloping a sharp edge that lies inside the contact
  int frictionZone = -1;           ///< the ground's friction zone at Q (-1: the tire set's mu)
  double muStatic = 0;             ///< the peak friction coefficient in effect at Q (the zone's or the tire set's)
  SimTK::Vec3 stationOnWheel{0};   ///< Q in the wheel's body frame [m]
  SimTK::Vec3 heading{1, 0, 0};    ///< e_x [Ground]
  SimTK::Vec3 lateral{0, 0, 1};    ///< e_y [Ground]
  double deflection = 0;           ///< [m]
  double deflectionRate = 0;       ///< [m/s], positive while compressing
  double slipSpeed = 0;            ///< v_sx [m/s]
  double lateralSlipSpeed = 0;     ///< [m/s]
  double forwardSpeed = 0;         ///< wheel centre along e_x [m/s]
  double slipAngle = 0;            ///< alpha [rad]
  double rollingSpeed = 0;         ///< w = Omega·R [m/s]
  double normalForce = 0;          ///< F_z [N], along n
  double longitudinalForce = 0;    ///< F_x [N], along e_x
  double lateralForce = 0;         ///< F_y [N], along e_y
  double rollingMoment = 0;        ///< M_y [N·m], signed like the rolling (applied opposite)
  TirePair patchDeflection{};      ///< brush tire: the contact patch's deflection (z_x, z_y) [m]
  TirePair patchDeflectionRate{};  ///< brush tire: its rate [m/s]

  /// |F_x| / (mu_s·F_z): how much of the grip the longitudinal force uses (0 when not touching).
  double frictionUse() const;
  /// Where the normal force acts when it is spread over an edge's stretches (empty: all of it at Q;
  /// friction and the rolling moment always act at Q).
  std::vector<NormalLoadShare> normalLoads;

  /// The force on the wheel at Q [N, Ground].
  SimTK::Vec3 force() const;
  /// The rolling-resistance torque on the wheel [N·m, Ground].
  SimTK::Vec3 torque(const SimTK::UnitVec3& spinAxis) const;
};

/// The contact carrying the largest normal force of `contacts` (an untouching one if there is none).
TireContact largestContact(const std::vector<TireContact>& contacts);
/// The sum of the contacts' normal forces [N].
double totalLoad(const std::vector<TireContact>& contacts);

/// The tire force element of one wheel. A Simbody handle: no data of its own, copies share the element.
class TireForce : public SimTK::Force::Custom {
 public:
  TireForce() = default;
  /// `wheel` spins about its body z axis; `law` holds the tire set, wheel radius and switches.
  /// `spinScale`: the true wheel's spin relative to the chassis per unit of the wheel body's (1 unless
  /// the body also stands for the rotor: vehicle_model.h, ReducedDrivetrain, where it is 1/s). The
  /// contact's velocity and the rolling speed use the true wheel's spin, and the force's moment about
  /// the axle does its virtual work on that spin (a mobility force corrects the body's share).
  /// `ground`: the surface it rolls on (null: flat, with the tire set's friction everywhere).
  TireForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheel, const TireLaw& law,
            double spinScale = 1, std::shared_ptr<const ground::GroundProfile> ground = nullptr);

  /// Every contact at `state` (realized to Stage::Velocity): none or one (the smooth ground's or the
  /// enveloping one over an edge).
  std::vector<TireContact> contacts(const SimTK::State& state) const;
  /// The contact carrying the largest normal force (an untouching one if there is none).
  TireContact contact(const SimTK::State& state) const;
  /// The sum of the contacts' normal forces: the wheel's load [N].
  double load(const SimTK::State& state) const;
  const TireLaw& law() const;

  class Implementation;

 private:
  const Implementation& impl() const;
};

}  // namespace ridersim::vehicle
