#pragma once
// A pinhole camera in the Ground frame and its OpenGL-convention matrices.
//
// Ground frame (see DESIGN.md): x forward, y up, z to the driver's right; lengths in metres, angles
// in radians. The math here is pure (no OpenGL calls), so it is unit-tested and also used by the
// tests to predict where a point must appear in a rendered image.

#include <optional>
#include <string>
#include <vector>

#include "core/simbody.h"
#include "render/matrix4.h"

namespace ridersim::render {

/// Where the camera is and how it sees.
struct CameraSpec {
  SimTK::Vec3 eye{0, 1, 5};     ///< camera position in Ground [m]
  SimTK::Vec3 target{0, 1, 0};  ///< point at the centre of the image, in Ground [m]
  SimTK::Vec3 up{0, 1, 0};      ///< direction that appears upward in the image (any length)
  double verticalFieldOfView = 40 * SimTK::Pi / 180;  ///< full vertical opening angle [rad]
  double nearDistance = 0.05;  ///< near clipping distance from the eye [m]
  double farDistance = 200;    ///< far clipping distance from the eye [m]
};

/// Throws InputError (key "camera") if the camera cannot form an image: eye at the target, `up`
/// parallel to the line of sight, field of view outside (0, 180°), or not 0 < near < far.
void validateCamera(const CameraSpec& camera);

/// The view matrix: maps Ground coordinates to eye coordinates (x right, y up, looking along -z),
/// like gluLookAt.
Matrix4 lookAtMatrix(const SimTK::Vec3& eye, const SimTK::Vec3& target, const SimTK::Vec3& up);

/// The projection matrix: eye coordinates to clip coordinates, like gluPerspective.
/// `aspect` = image width / height.
Matrix4 perspectiveMatrix(double verticalFieldOfView, double aspect, double nearDistance,
                               double farDistance);

/// A point's place in an image of width x height pixels.
struct PixelPosition {
  double x = 0;      ///< pixels from the left edge (pixel centres at k + 0.5)
  double y = 0;      ///< pixels from the top edge
  double depth = 0;  ///< distance along the line of sight from the eye [m]
};

/// Where `point_G` lands in a width x height image seen by `camera`; nothing if the point is behind
/// the eye or outside the near/far range. The result may lie outside the image.
std::optional<PixelPosition> projectToPixel(const CameraSpec& camera, int width, int height,
                                            const SimTK::Vec3& point_G);

/// Options shared by the named views.
struct ViewOptions {
  double distance = 4.0;  ///< distance from the eye to the target [m]
  double verticalFieldOfView = 40 * SimTK::Pi / 180;  ///< [rad]
  /// Heading of the tracked body for the "follow" view: rotation about Ground +y from +x [rad]
  /// (see headingOf()). The fixed views ignore it.
  double heading = 0;
};

/// The named views, in the order they are listed in messages: "side" (from the driver's right, +z,
/// so forward is to the right of the image), "front" (from ahead, +x), "three-quarter" (front-right
/// and above), "top" (from above, forward up in the image) and "follow" (behind-right and above the
/// target, turning with ViewOptions::heading, for a camera that tracks the vehicle).
const std::vector<std::string>& knownViewNames();

/// The camera of view `name` looking at `target_G` (in Ground [m]). Throws InputError (key "view")
/// for an unknown name, listing the known ones and suggesting the closest.
CameraSpec cameraForView(const std::string& name, const SimTK::Vec3& target_G, const ViewOptions& options = {});

/// Throws InputError naming `key` for an unknown view among `views` (checked before a run starts, and
/// before a replay draws anything).
void validateViews(const std::vector<std::string>& views, const std::string& key);

/// The heading of a body for the follow view: the angle about Ground +y from Ground +x to the body's
/// x axis projected on the ground plane [rad]; 0 when that axis is vertical.
double headingOf(const SimTK::Rotation& R_GB);

}  // namespace ridersim::render
