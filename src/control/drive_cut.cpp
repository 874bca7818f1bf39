#include "control/drive_cut.h"

#include <cmath>

namespace ridersim::control {

bool driveCutDue(const ProductControllerSettings& settings, const DriveCutInputs& in) {
  // A still, upright chassis has no swing left to roll the unpowered wheels.
  const bool settled = std::abs(in.pitch) <= settings.driveCutPitch && std::abs(in.pitchRate) <= settings.driveCutPitchRate;
  // ... and, if asked, with no momentum left to roll them on (0: not asked).
  const bool still = settings.driveCutDrift <= 0 || std::abs(in.unpoweredSpeed) <= settings.driveCutDrift;
  return in.stopped && settled && still && in.sinceLastFoot >= settings.driveCutDelay - 1e-9;
}

}  // namespace ridersim::control
