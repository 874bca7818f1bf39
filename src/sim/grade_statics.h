#pragma once
// The statics of the vehicle at constant speed on a grade (the planar model; src/ground/README.md, "Ground"): the
// tires push the whole vehicle (weight W = M_total·g, rider included) along the slope with
// W·sin(beta) and roll against the resistance f_v·W·cos(beta) of eq. 7, which acts at the unloaded
// radius R; the traction acts at the loaded radius r. So both wheels together need
//     tau(beta) = W·(r·sin(beta) + f_v·R·cos(beta))
// in the direction of travel: driving uphill, and braking downhill once r·|sin(beta)| > f_v·R·cos(beta).
// The hand calculation a run's grade report (sim/grade_monitor.h) is read against.

#include <optional>

namespace ridersim::sim {

struct GradeStatics {
  double weight = 0;             ///< W = M_total·g [N]
  double loadedRadius = 0;       ///< r [m]
  double wheelRadius = 0;        ///< R [m]
  double rollingResistance = 0;  ///< f_v [-]

  /// Both wheels' torque at constant speed on `grade` (tan(beta), positive uphill) [N·m].
  double torqueOn(double grade) const;
  /// The steepest grade (tan(beta)) on which a total wheel torque `torque` [N·m] holds the vehicle at
  /// constant speed. Empty when the torque exceeds what any slope up to a vertical wall demands.
  std::optional<double> steepestGrade(double torque) const;
};

}  // namespace ridersim::sim
