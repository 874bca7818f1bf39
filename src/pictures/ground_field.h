#pragma once
// The ground the tires roll on as the renderer's surface field (render/ground_surface.h): the same
// height function and friction zones (ground/ground_profile.h), so that whatever the ground file holds
// is drawn where the tires meet it.

#include <optional>

#include "ground/ground_profile.h"
#include "render/ground_surface.h"

namespace ridersim::pictures {

/// h(x, z) and the friction zones of `ground` (which must outlive the field), zones of the same
/// friction coefficients given one index, so one colour.
render::SurfaceField surfaceFieldOf(const ground::GroundProfile& ground);

/// The drawn surface of one ground for a sequence of pictures (snapshots, a film's frames): built again
/// only when a camera's square (render::surfaceSquare) differs from the last one's, its shadow plane
/// set for each camera, so that each picture is the one a freshly built surface gives.
class GroundSurfaceCache {
 public:
  /// `ground` must outlive the cache.
  explicit GroundSurfaceCache(const ground::GroundProfile& ground) : field_(surfaceFieldOf(ground)) {}
  const render::GroundSurface& surfaceFor(const render::CameraSpec& camera, const render::RenderStyle& style);
  int builds() const { return builds_; }

 private:
  render::SurfaceField field_;
  std::optional<render::SurfaceSquare> square_;
  render::GroundSurface surface_;
  int builds_ = 0;
};

}  // namespace ridersim::pictures
