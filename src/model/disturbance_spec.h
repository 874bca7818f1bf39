#pragma once
// Disturbances of a run (scenario key `disturbances`, issue 15), SI: pushes and gusts (forces on a
// segment of the driver over a time window) and payloads (point masses rigidly attached to the
// vehicle or the driver). No scenario without the key gets any of them, so every other run keeps its
// model, its outputs and its results.
//
// Conventions (src/model/README.md, "Disturbances"):
//  - A push of "F newtons for T seconds" is a smoothed rectangle (model/force_pulse.h) with edges of
//    `edge` seconds: it begins at `start`, is at F/2 at start + edge/2, holds F, and is back at F/2
//    at start + T + edge/2 and at zero at start + T + edge. Its width at half force is T, its impulse
//    exactly F·T. A gust gives its rise, hold and fall separately.
//  - Direction: `forward`, `backward`, `left`, `right` are horizontal, relative to the vehicle's
//    heading at the disturbance's start (the chassis x axis projected on the ground), and then fixed in
//    Ground for the whole disturbance (a pedestrian or the wind pushes in a direction of the street,
//    not one that turns with the vehicle); or a vector in Ground (x forward at the start of the run,
//    y up, z right), normalised.
//  - The force acts at a point fixed on the segment, in the segment's frame (anthropometry/segment.h:
//    origin at its proximal joint, axes parallel to Ground in the upright anatomical posture).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "anthropometry/segment.h"
#include "core/named_enum.h"
#include "core/side.h"
#include "core/units.h"
#include "model/force_pulse.h"

namespace ridersim::model {

enum class ExternalForceKind { Push, Gust };

}  // namespace ridersim::model

namespace ridersim {

template <>
struct EnumNames<model::ExternalForceKind> {
  static constexpr std::array<std::pair<model::ExternalForceKind, std::string_view>, 2> table{
      {{model::ExternalForceKind::Push, "push"}, {model::ExternalForceKind::Gust, "gust"}}};
};

}  // namespace ridersim

namespace ridersim::model {

/// How a force's direction is given: relative to the heading at its start, or in Ground.
enum class ForceDirection { Forward, Backward, Left, Right, Ground };

}  // namespace ridersim::model

namespace ridersim {

template <>
struct EnumNames<model::ForceDirection> {
  static constexpr std::array<std::pair<model::ForceDirection, std::string_view>, 4> table{
      {{model::ForceDirection::Forward, "forward"},
       {model::ForceDirection::Backward, "backward"},
       {model::ForceDirection::Left, "left"},
       {model::ForceDirection::Right, "right"}}};
};

}  // namespace ridersim

namespace ridersim::model {

/// A segment of the driver (Table III's 16), by kind and side (none for the midline ones).
struct SegmentRef {
  anthropometry::SegmentKind kind = anthropometry::SegmentKind::Torso;
  std::optional<Side> side = anthropometry::kMidline;
};

/// A push or a gust on a driver segment.
struct ExternalForceSpec {
  std::string key = "disturbances[0].push";  ///< where the scenario gives it (messages, outputs)
  ExternalForceKind kind = ExternalForceKind::Push;
  ForcePulse pulse;
  SegmentRef segment;
  /// The point of application: "com" (the segment's centre of mass) or one of the segment's landmarks
  /// (anthropometry/segment.h, e.g. the torso's "neck"); empty: `point`.
  std::string pointName = "com";
  std::array<double, 3> point{0, 0, 0};  ///< [m], segment frame, when pointName is empty
  ForceDirection direction = ForceDirection::Forward;
  std::array<double, 3> groundDirection{1, 0, 0};  ///< unit vector in Ground, for ForceDirection::Ground
  /// The response is settled once |speed - its set-point| (both measured from their values at the
  /// start) stays below `settleSpeed` and |pitch - the pitch at the start| below `settlePitch`
  /// (sim/disturbance_monitor.h).
  double settleSpeed = 0.02;                  ///< [m/s]
  double settlePitch = 0.5 * units::kDegree;  ///< [rad]
  double settleHold = 0.5;                    ///< ... for at least this long before the window ends [s]
};

/// What a payload is fixed to.
enum class PayloadMount { Chassis, Handlebar, Segment };

/// The vehicle mounts by name (a segment is named by its segment: anthropometry::segmentName).
}  // namespace ridersim::model

namespace ridersim {

template <>
struct EnumNames<model::PayloadMount> {
  static constexpr std::array<std::pair<model::PayloadMount, std::string_view>, 2> table{
      {{model::PayloadMount::Chassis, "chassis"}, {model::PayloadMount::Handlebar, "handlebar"}}};
};

}  // namespace ridersim

namespace ridersim::model {

/// A point mass rigidly attached: a bag on the handlebar, a load on the platform, a backpack.
struct PayloadSpec {
  std::string key = "disturbances[0].payload";  ///< where the scenario gives it
  double mass = 0;  ///< [kg]
  PayloadMount mount = PayloadMount::Handlebar;
  SegmentRef segment;  ///< for PayloadMount::Segment
  /// Where [m]: chassis: in the chassis frame (origin on the axle midway between the wheels);
  /// handlebar: from the midpoint of the two grips, chassis axes; segment: in the segment's frame.
  std::array<double, 3> position{0, 0, 0};
};

struct DisturbanceSpec {
  std::vector<ExternalForceSpec> forces;  ///< pushes and gusts, in the order of the file
  std::vector<PayloadSpec> payloads;
  bool empty() const { return forces.empty() && payloads.empty(); }
};

}  // namespace ridersim::model
