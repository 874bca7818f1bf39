#pragma once
// AnkleLock: a Simbody constraint that sets the dorsiflexion of the ankles to a schedule in time.
//
// At each ankle k the angle between the foot's forward axis and the calf's long axis is
// theta_k(t) = angle0_k - delta(t), delta being the dorsiflexion beyond the reference pose (more
// dorsiflexion leans the shank forward, toward the foot's axis). Inversion and axial rotation stay
// free. Like Simbody's ConstantAngle, whose equation it generalises, but one equation for all the
// ankles it holds, on their mean:
//     perr = (1/n) sum_k [ b_k·f_k - cos(theta_k(t)) ],   b_k: foot k's x axis, f_k: calf k's y axis,
// with the torque (lambda/n)·(f_k x b_k) on each calf and its opposite on each foot.
// Why one equation for both ankles: with both feet on the platform and knees and hips prescribed, the
// leg loop already ties one ankle's dorsiflexion to the other's, so a lock per ankle would make two
// equations of which one is redundant (Simbody then shares the moment by a rank-revealing
// factorization, at a cost in every step). Holding the mean fixes both, shares the moment equally
// between the ankles by construction, and is one equation fewer (src/sim/README.md, "Speed").

#include <functional>
#include <vector>

#include "core/simbody.h"

namespace ridersim::driver {

/// Dorsiflexion beyond the reference [rad] and its first two time derivatives at time t [s].
struct DorsiflexionSample {
  double angle = 0, rate = 0, acceleration = 0;
};
using DorsiflexionSchedule = std::function<DorsiflexionSample(double)>;

/// One ankle the lock holds: its foot and calf and, `angle0`, the angle between the foot's x axis and
/// the calf's y axis in the reference pose [rad].
struct LockedAnkle {
  SimTK::MobilizedBody* foot = nullptr;
  SimTK::MobilizedBody* calf = nullptr;
  double angle0 = 0;
};

class AnkleLock : public SimTK::Constraint::Custom {
 public:
  AnkleLock(const std::vector<LockedAnkle>& ankles, DorsiflexionSchedule schedule);
};

}  // namespace ridersim::driver
