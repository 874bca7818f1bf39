#pragma once
// The platform's load cells: what a force plate under one foot reports.
//
// A real self-balancing vehicle weighs its rider with load cells under the platform; a force plate
// reports, per foot, the force normal to its surface, the shear in its plane, the centre of pressure
// (COP: the point of the surface about which the foot's load has no moment in the plane) and the
// free moment about the normal. Here the reading is computed from the load the foot exerts on the
// platform, in the platform's stance frame S: origin on the standing surface, x forward, y up (the
// surface normal), z to the driver's right (driver/driver_model.h).
//
// Pure geometry: no Simbody system, so it can be checked against hand calculations.

#include "core/simbody.h"

namespace ridersim::interface {

/// One foot's force-plate reading, stance frame S. A foot pushing down gives normal > 0.
struct LoadCellReading {
  double normal = 0;          ///< force along -y (into the platform) [N]
  SimTK::Vec3 shear{0};       ///< force in the surface plane (y component 0) [N]
  SimTK::Vec3 cop{0};         ///< centre of pressure on the surface (y = 0) [m]; origin when unloaded
  double freeMoment = 0;      ///< moment about the surface normal through the COP [N·m]
  bool loaded() const { return normal > 0; }
};

/// The reading for a foot that exerts `force` [N] and `moment` [N·m] about `point` on the platform,
/// all in S. A foot that pulls (normal <= 0) has no centre of pressure: cop stays at the origin.
LoadCellReading readLoadCell(const SimTK::Vec3& point, const SimTK::Vec3& moment, const SimTK::Vec3& force);

/// Where a sole can press: its fore-aft extent and half width in S [m].
struct SoleOutline {
  double heelX = 0, toeX = 0;   ///< rear and front edges (x)
  double centreZ = 0;           ///< lateral centre (z)
  double halfWidth = 0;
};

/// How a foot's reading compares with what a standing foot can do. The three conditions are
/// independent: a foot rolled onto its toe can slide as well (the inner foot in scenario E's turn),
/// so each is reported on its own instead of the first one found hiding the others.
struct FootContact {
  bool lifting = false;  ///< would pull on the platform (normal <= 0)
  bool tipping = false;  ///< pressing, but the COP is beyond the heel, toe or sides: it would roll onto an edge
  bool sliding = false;  ///< pressing, and |shear| is beyond static friction: it would slide

  bool standing() const { return !lifting && !tipping && !sliding; }
  /// Lifting or tipping: the foot no longer stands flat on its sole.
  bool offSole() const { return lifting || tipping; }
  bool operator==(const FootContact& o) const {
    return lifting == o.lifting && tipping == o.tipping && sliding == o.sliding;
  }
};

FootContact classifyFoot(const LoadCellReading& reading, const SoleOutline& sole, double frictionCoefficient);

}  // namespace ridersim::interface
