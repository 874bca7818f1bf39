#pragma once
// The adjustable handlebar stem: the grip height a subject's hands reach comfortably in a posture.
//
// bodies/vehicle.yaml gives the nominal grip height (the paper's Table III) and the stem's range;
// the posture file's `handlebar` rule (driver::HandlebarRule) says how to choose within it:
// - fixed: the nominal height, kept whenever the solved elbows flex within the posture's comfortable
//   range; otherwise the least stem movement that brings them into it (e.g. a tall subject who cannot
//   reach the paper's grips in the paper's half-squat);
// - fit: the height at which the solved elbows flex by the posture's target, clamped to the range.
// The stance is placed as on the vehicle (reference-pose COM over the axle), so the arm pose found
// here is the one the driver model builds.

#include "anthropometry/segment_set.h"
#include "core/simbody.h"
#include "driver/driver_posture.h"
#include "driver/reference_pose.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim::model {

struct HandlebarSetting {
  double gripAboveAxle = 0;        ///< [m] chosen stem setting
  SimTK::Transform X_VS;           ///< the stance in the vehicle frame
  driver::ReferencePose pose;      ///< segment frames in the stance frame
};

/// Grip centres (left, right) in the vehicle frame for a grip height [m].
std::array<SimTK::Vec3, 2> gripStations(const vehicle::VehicleGeometry& g, double gripAboveAxle);

/// The stem setting for this subject in this posture. Throws InputError (key "handlebar") if no
/// height in the stem range lets the hands reach the grips.
HandlebarSetting fitHandlebar(const vehicle::VehicleGeometry& g, const anthropometry::SegmentSet& set,
                              const driver::DriverPosture& posture);

}  // namespace ridersim::model
