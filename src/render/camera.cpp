#include "render/camera.h"

#include <cmath>

#include "core/diagnostics.h"
#include "core/yaml_reader.h"

namespace ridersim::render {

namespace {

const double kDegree = SimTK::Pi / 180;

// Elevations of the named views above the ground plane. Low for side and front so that heights read
// true, higher for the oblique views so that the ground grid shows depth.
const double kSideElevation = 8 * kDegree;
const double kObliqueElevation = 22 * kDegree;
// The three-quarter view sits halfway between the front (+x) and the right side (+z); the follow
// view 35° off straight behind, toward the right, so that the wheels are seen in profile.
const double kThreeQuarterAzimuth = 45 * kDegree;
const double kFollowOffRear = 35 * kDegree;

// Unit vector from the target toward the eye: azimuth from +x toward +z, elevation above the ground.
SimTK::Vec3 directionFrom(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
          std::cos(elevation) * std::sin(azimuth)};
}

[[noreturn]] void cameraError(const std::string& message) { throw InputError("camera", message); }

}  // namespace

void validateCamera(const CameraSpec& camera) {
  const SimTK::Vec3 sight = camera.target - camera.eye;
  if (sight.norm() < 1e-9) cameraError("the eye and the target are the same point");
  if (camera.up.norm() < 1e-12 || (sight % camera.up).norm() < 1e-9 * sight.norm() * camera.up.norm())
    cameraError("the up direction is zero or parallel to the line of sight");
  if (!(camera.verticalFieldOfView > 0 && camera.verticalFieldOfView < SimTK::Pi))
    cameraError("the vertical field of view must be in (0, 180) degrees, got " +
                std::to_string(camera.verticalFieldOfView / kDegree));
  if (!(camera.nearDistance > 0 && camera.farDistance > camera.nearDistance))
    cameraError("the clipping distances must satisfy 0 < near < far, got near " +
                std::to_string(camera.nearDistance) + " m, far " + std::to_string(camera.farDistance) + " m");
}

Matrix4 lookAtMatrix(const SimTK::Vec3& eye, const SimTK::Vec3& target, const SimTK::Vec3& up) {
  const SimTK::Vec3 forward = (target - eye).normalize();
  const SimTK::Vec3 right = (forward % up).normalize();
  const SimTK::Vec3 trueUp = right % forward;
  Matrix4 m;
  for (int j = 0; j < 3; ++j) {
    m(0, j) = right[j];
    m(1, j) = trueUp[j];
    m(2, j) = -forward[j];
  }
  m(0, 3) = -dot(right, eye);
  m(1, 3) = -dot(trueUp, eye);
  m(2, 3) = dot(forward, eye);
  m(3, 3) = 1;
  return m;
}

Matrix4 perspectiveMatrix(double verticalFieldOfView, double aspect, double nearDistance,
                               double farDistance) {
  const double f = 1 / std::tan(verticalFieldOfView / 2);
  Matrix4 m;
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (farDistance + nearDistance) / (nearDistance - farDistance);
  m(2, 3) = 2 * farDistance * nearDistance / (nearDistance - farDistance);
  m(3, 2) = -1;
  return m;
}

std::optional<PixelPosition> projectToPixel(const CameraSpec& camera, int width, int height,
                                            const SimTK::Vec3& point_G) {
  const SimTK::Vec4 p(point_G[0], point_G[1], point_G[2], 1);
  const SimTK::Vec4 eyeCoords = lookAtMatrix(camera.eye, camera.target, camera.up) * p;
  const double depth = -eyeCoords[2];
  if (depth < camera.nearDistance || depth > camera.farDistance) return std::nullopt;
  const double aspect = static_cast<double>(width) / height;
  const SimTK::Vec4 clip =
      perspectiveMatrix(camera.verticalFieldOfView, aspect, camera.nearDistance, camera.farDistance) * eyeCoords;
  const double ndcX = clip[0] / clip[3], ndcY = clip[1] / clip[3];
  return PixelPosition{(ndcX + 1) / 2 * width, (1 - ndcY) / 2 * height, depth};
}

const std::vector<std::string>& knownViewNames() {
  static const std::vector<std::string> names{"side", "front", "three-quarter", "top", "follow"};
  return names;
}

CameraSpec cameraForView(const std::string& name, const SimTK::Vec3& target_G, const ViewOptions& options) {
  if (!(options.distance > 0)) throw InputError("view", "the camera distance must be > 0 m");
  CameraSpec camera;
  camera.target = target_G;
  camera.verticalFieldOfView = options.verticalFieldOfView;
  SimTK::Vec3 towardEye;
  if (name == "side") {
    towardEye = directionFrom(SimTK::Pi / 2, kSideElevation);
  } else if (name == "front") {
    towardEye = directionFrom(0, kSideElevation);
  } else if (name == "three-quarter") {
    towardEye = directionFrom(kThreeQuarterAzimuth, kObliqueElevation);
  } else if (name == "top") {
    towardEye = {0, 1, 0};
    camera.up = {1, 0, 0};  // forward is up in the image, the driver's right to the right
  } else if (name == "follow") {
    // Azimuth of the heading h (from +x toward +z) is -h; behind is that plus 180°, and turning back
    // toward the right side (+z side of the body) subtracts the offset.
    towardEye = directionFrom(-options.heading + SimTK::Pi - kFollowOffRear, kObliqueElevation);
  } else {
    std::string list;
    for (const std::string& known : knownViewNames()) list += (list.empty() ? "" : ", ") + known;
    const std::string close = yaml::closestMatch(name, knownViewNames());
    throw InputError("view", "unknown view '" + name + "'; known views: " + list +
                                 (close.empty() ? "" : "; did you mean '" + close + "'?"));
  }
  camera.eye = target_G + options.distance * towardEye;
  camera.farDistance = std::max(camera.farDistance, 20 * options.distance);
  camera.nearDistance = std::min(camera.nearDistance, options.distance / 10);
  return camera;
}

void validateViews(const std::vector<std::string>& views, const std::string& key) {
  for (const std::string& v : views) {
    try {
      cameraForView(v, SimTK::Vec3(0));
    } catch (const InputError& e) {
      throw InputError(key, e.diagnostics().front().message);
    }
  }
}

double headingOf(const SimTK::Rotation& R_GB) {
  const SimTK::Vec3 x = R_GB.x();
  if (std::hypot(x[0], x[2]) < 1e-9) return 0;
  return std::atan2(-x[2], x[0]);
}

}  // namespace ridersim::render
