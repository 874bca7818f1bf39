#pragma once
// Offscreen pictures of a Simbody system: ground, grid, shadows and every decoration of every body,
// drawn by software OpenGL (OSMesa) without a display, a GPU or simbody-visualizer.
//
//   Renderer renderer(1280, 720);
//   Image image = renderer.render(system, state, cameraForView("side", target_G), RenderStyle{});
//   writePng(image, "snapshots/side-t2.00.png");
//
// What is drawn is what the model declared with Body::addDecoration() (Stage::Topology artwork) and
// any Stage::Position artwork, each at X_GB * X_BD with its colour, opacity, scale factors and
// representation. The renderer never changes the system or the state.

#include <memory>

#include "core/simbody.h"
#include "render/camera.h"
#include "render/ground_surface.h"
#include "render/image.h"
#include "render/render_style.h"

namespace ridersim::render {

class OffscreenContext;
class SceneDrawer;

/// Renders images of one size. Holds an OSMesa context, so create one per thread and reuse it.
class Renderer {
 public:
  /// Largest accepted width or height [pixels].
  static constexpr int kMaxSize = 8192;
  /// Largest supersampling factor (each output pixel averages factor² samples).
  static constexpr int kMaxSupersampling = 4;

  /// A renderer for width x height images, each pixel the average of supersampling² samples (edge
  /// smoothing; 1 turns it off). Throws InputError (key "resolution" or "supersampling") for sizes
  /// outside [1, kMaxSize] or a factor outside [1, kMaxSupersampling]. The factor is lowered if the
  /// supersampled buffer would exceed OSMesa's limit.
  Renderer(int width, int height, int supersampling = 2);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int supersampling() const { return supersampling_; }

  /// The picture of `system` in `state` (realized here to Stage::Position if it is not yet) seen by
  /// `camera`, on the ground `ground` (render/ground_surface.h; null: the plane y = groundHeight).
  /// Throws InputError for an unusable camera (see validateCamera) or style.
  Image render(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
               const RenderStyle& style = {}, const SurfaceField* ground = nullptr);
  /// The same on a surface already built (buildGroundSurface for this camera's square and style), so
  /// that a sequence of pictures can share one.
  Image render(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
               const RenderStyle& style, const GroundSurface& ground);

 private:
  Image draw(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
             const RenderStyle& style, const GroundSurface* ground);

  int width_, height_, supersampling_;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<SceneDrawer> drawer_;
};

/// Throws InputError (key "style") for values that cannot be drawn: colours outside [0, 1], a
/// non-positive grid spacing or ground size, a shadow opacity outside [0, 1], a depth cue that ends
/// before it starts.
void validateStyle(const RenderStyle& style);

}  // namespace ridersim::render
