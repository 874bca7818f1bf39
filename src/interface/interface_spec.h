#pragma once
// How the driver meets the vehicle (bodies/driver-interface.yaml), SI: the hand-handle coupling,
// the share of body weight the hands carry standing still, and the shoe-platform contact the load
// cells watch.
//
// The grip's values are for the file's reference adult; another subject's come from its build
// (forSubject). The grip lumps the arm's endpoint compliance, and an arm's endpoint stiffness is its
// joint stiffness seen through the arm's Jacobian, K_end = J^-T K_joint J^-1 (Mussa-Ivaldi, Hogan &
// Bizzi 1985; Hogan 1985). The joints scale as the joints file's do (stiffness by m·h, damping by
// m·h^1.5: driver/driver_posture.h) and J grows with arm length, i.e. with h, so the endpoint
// stiffness scales by m/h and its damping by m/h^0.5; the hand's torsional coupling (no lever) like
// the joints. That keeps the hand-arm mode's damping ratio and, at one height, makes every force of
// the grip proportional to body mass, as the body's own inertial load is.

#include <optional>
#include <string>

#include "interface/grip_coupling.h"

namespace ridersim::interface {

struct FootSpec {
  double frictionCoefficient = 0;  ///< static friction, shoe sole on the platform mat
  double soleWidthOfLength = 0;    ///< sole width as a fraction of foot length
};

/// The build a file's grip values are for.
struct GripReferenceBuild {
  double bodyMass = 0;    ///< [kg]
  double bodyHeight = 0;  ///< [m]
};

struct DriverInterfaceSpec {
  GripSpec grip;
  /// The build `grip` holds for; none: the values hold for every subject as given.
  std::optional<GripReferenceBuild> gripReference;
  /// What both hands together exert on the handlebar standing still, as fractions of body weight:
  /// down (positive pushes the bar down) and forward (positive pushes the bar forward).
  double standingHandLoadDown = 0;
  double standingHandLoadForward = 0;
  FootSpec feet;

  /// This spec with the grip brought to a subject of `bodyMass` [kg] and `bodyHeight` [m] (the
  /// scaling above); unchanged without a reference build.
  DriverInterfaceSpec forSubject(double bodyMass, double bodyHeight) const;
};

/// Readers; each throws InputError listing every problem of the file.
DriverInterfaceSpec loadDriverInterface(const std::string& file);
DriverInterfaceSpec parseDriverInterface(const std::string& text, const std::string& name);

}  // namespace ridersim::interface
