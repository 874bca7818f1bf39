#pragma once
// How a rotor is coupled to its wheel (vehicle_model.h), and the names a scenario gives the choices
// (simulation.gear_constraint). Apart from vehicle_model.h so that a scenario names one without Simbody.

#include "core/named_enum.h"

namespace ridersim::vehicle {

/// The Simbody constraint that couples rotor and wheel.
enum class GearConstraint {
  CoordinateCoupler,  ///< holonomic q_rotor - N·q_wheel = 0: the angles stay exactly in ratio
  SpeedCoupler,       ///< nonholonomic u_rotor - N·u_wheel = 0: angles may drift by the integration error
  Nonholonomic,       ///< the same as our own GearCoupling (vehicle/gear_coupling.h): cheaper per realization
  /// No rotor bodies and no constraint: each wheel is one body whose spin and inertia stand exactly
  /// for the wheel and its rotor together (see ReducedDrivetrain). The default: two constraint
  /// equations fewer, the same equations of motion.
  ReducedInertia,
};

/// The choices a scenario offers, the default first. SpeedCoupler (Simbody's own coupler, the same
/// equation as Nonholonomic at a higher cost) is for the benchmarks only and has no name.
}  // namespace ridersim::vehicle

namespace ridersim {

template <>
struct EnumNames<vehicle::GearConstraint> {
  static constexpr std::array<std::pair<vehicle::GearConstraint, std::string_view>, 3> table{{
      {vehicle::GearConstraint::ReducedInertia, "reduced"},
      {vehicle::GearConstraint::Nonholonomic, "speed"},
      {vehicle::GearConstraint::CoordinateCoupler, "coordinate"},
  }};
};

}  // namespace ridersim

