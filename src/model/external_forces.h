#pragma once
// ExternalForces: the pushes and gusts of a run (model/disturbance_spec.h) as one Simbody force
// element. Each acts at a station fixed on a body (a driver segment) with the magnitude of its
// ForcePulse, along a direction fixed in Ground for the whole disturbance. A direction given relative
// to the vehicle's heading is resolved at the disturbance's start by resolveDirection(), called from
// a scheduled event handler (model/disturbance_schedule.h) at that instant; until then the force is
// zero (so is its pulse). The resolved directions live in the State (core/force_memory.h), so a run is
// reproducible and a replay sees the same forces.

#include <vector>

#include "core/force_memory.h"
#include "core/simbody.h"
#include "model/disturbance_spec.h"

namespace ridersim::model {

/// One force, ready to act: its pulse, where it acts, and how its direction is given.
struct AppliedForce {
  ExternalForceKind kind = ExternalForceKind::Push;
  ForcePulse pulse;
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station{0};             ///< [m], body frame
  ForceDirection direction = ForceDirection::Forward;
  SimTK::Vec3 groundDirection{1, 0, 0};  ///< unit, Ground, for ForceDirection::Ground
};

class ExternalForces : public SimTK::Force::Custom::Implementation {
 public:
  /// `chassis` gives the heading the relative directions are taken from.
  ExternalForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                 SimTK::MobilizedBodyIndex chassis, std::vector<AppliedForce> applied);

  const std::vector<AppliedForce>& applied() const { return applied_; }
  /// Fixes force k's direction in Ground from the chassis' heading in `state` (Stage::Position).
  void resolveDirection(SimTK::State& state, int k) const;
  /// Force k on its body now [N, Ground] (Stage::Time; zero before its direction is resolved).
  SimTK::Vec3 force(const SimTK::State& state, int k) const;
  /// The sum of every force now [N, Ground] (what timeseries.csv records).
  SimTK::Vec3 total(const SimTK::State& state) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBodyIndex chassis_;
  std::vector<AppliedForce> applied_;
  /// Per force, its unit direction in Ground once resolved (zero before).
  ForceMemory<std::vector<SimTK::Vec3>> directions_;
};

/// The horizontal unit vector `direction` names, relative to the heading `forward` (a horizontal unit
/// vector); Ground: `groundDirection`. Left is +y × forward (Ground: z is to the right).
SimTK::Vec3 directionInGround(ForceDirection direction, const SimTK::Vec3& forward, const SimTK::Vec3& groundDirection);

}  // namespace ridersim::model
