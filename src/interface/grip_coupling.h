#pragma once
// The hands on the handlebar: a compliant hand-handle coupling instead of a weld.
//
// Each hand is tied to its grip by a translational spring-damper between the hand's grip point
// (its centre, landmark "grip") and the grip station on the handlebar, with per-axis stiffness and
// damping in the handlebar frame (x forward, y up, z right), plus a torsional spring-damper that
// holds the hand's orientation relative to the handle. The springs lump what lies in series between
// the hand's centre and the bar: palm and finger tissue and the endpoint compliance of the arm
// (the model's elbow is prescribed, so the arm's own give sits here). The force on the hand is
//
//     F = K (d0 - d) - C d',      d = hand point - grip station, handlebar axes,
//
// where d0 is a rest offset held in the State: it is chosen at the start so that the standing hand
// load equals the share of body weight the rider sets (a light grip), see setStandingLoad(), and the
// rider's slow postural control moves it (shiftLoad(), driver/postural_adaptation.h): d0 is where the
// arm holds the hand's equilibrium point, relative to the grip. A hand
// lets go when the load exceeds the maximal grip force: from then on it exerts nothing (released()).

#include <array>

#include "core/force_memory.h"
#include "core/state_cache.h"
#include "core/simbody.h"

namespace ridersim::interface {

/// Hand-handle coupling properties, SI, handlebar axes.
struct GripSpec {
  SimTK::Vec3 stiffness{0};        ///< [N/m]
  SimTK::Vec3 damping{0};          ///< [N·s/m]
  double torsionalStiffness = 0;   ///< [N·m/rad], about every axis
  double torsionalDamping = 0;     ///< [N·m·s/rad]
  double maxForce = 0;             ///< load beyond which the hand lets go [N]
};

/// One hand and its grip.
struct GripPoint {
  SimTK::MobilizedBodyIndex hand;      ///< the hand segment
  SimTK::Vec3 handStation{0};          ///< grip point in the hand frame [m]
  SimTK::MobilizedBodyIndex handlebar; ///< the body holding the grips
  SimTK::Vec3 barStation{0};           ///< grip centre in the handlebar frame [m]
  SimTK::Rotation R_BH0;               ///< hand orientation in the handlebar frame when gripping at rest
};

/// Load on a body at a point, Ground axes: force [N] and moment about the point [N·m].
struct GripLoad {
  SimTK::Vec3 point{0};
  SimTK::Vec3 force{0};
  SimTK::Vec3 moment{0};
};

class GripCoupling : public SimTK::Force::Custom::Implementation {
 public:
  GripCoupling(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
               GripSpec spec, std::array<GripPoint, 2> grips);

  const GripSpec& spec() const { return spec_; }
  const GripPoint& grip(int side) const { return grips_[side]; }

  /// The load the bar exerts on hand `side` (0 left, 1 right) at its grip point (Stage::Velocity).
  GripLoad loadOnHand(const SimTK::State& state, int side) const;

  /// Sets the rest offsets so that, with the hands exactly on the grips and at rest, each hand
  /// exerts `handOnBar` [N, handlebar axes] on the bar.
  void setStandingLoad(SimTK::State& state, const SimTK::Vec3& handOnBar) const;

  /// Moves hand `side`'s rest offset so that, the hand staying where it is, the load the bar exerts on
  /// it changes by `change` [N, Ground] (Stage::Position): the arm's equilibrium point moves.
  void shiftLoad(SimTK::State& state, int side, const SimTK::Vec3& change) const;

  bool released(const SimTK::State& state, int side) const;
  /// Lets hand `side` go for the rest of the run.
  void release(SimTK::State& state, int side) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  void realizeTopology(SimTK::State& state) const override;

 private:
  struct Memory {
    std::array<SimTK::Vec3, 2> restOffset{{SimTK::Vec3(0), SimTK::Vec3(0)}};  ///< d0, handlebar axes
    std::array<bool, 2> released{{false, false}};
  };
  /// Hand point minus grip station, and its rate, in handlebar axes; hand rotation vector in the
  /// handlebar frame relative to R_BH0 and the relative angular velocity, handlebar axes.
  struct Deflection {
    SimTK::Vec3 d, dDot, theta, omega;
    SimTK::Rotation R_GB;
    SimTK::Vec3 handPoint;  ///< the hand's grip point in Ground
  };
  /// Both hands' deflections (Stage::Velocity), computed once per state for calcForce and the
  /// readers of the hand loads (the load cells, the postural adaptation).
  const Deflection& deflection(const SimTK::State& state, int side) const;
  Deflection computeDeflection(const SimTK::State& state, int side) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  GripSpec spec_;
  std::array<GripPoint, 2> grips_;
  ForceMemory<Memory> memory_;
  StateCache<std::array<Deflection, 2>> deflections_;
};

}  // namespace ridersim::interface
