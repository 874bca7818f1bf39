#include "pictures/ground_field.h"

#include <memory>
#include <vector>

namespace ridersim::pictures {

render::SurfaceField surfaceFieldOf(const ground::GroundProfile& ground) {
  // Zones of the same friction are one surface to the tires, so one colour: each zone is drawn as the
  // first zone with its coefficients.
  const std::vector<ground::FrictionZone>& zones = ground.spec().frictionZones;
  auto colourOf = std::make_shared<std::vector<int>>(zones.size());
  for (std::size_t i = 0; i < zones.size(); ++i) {
    std::size_t first = 0;
    while (zones[first].muStatic != zones[i].muStatic || zones[first].muDynamic != zones[i].muDynamic) ++first;
    (*colourOf)[i] = static_cast<int>(first);
  }
  render::SurfaceField field;
  field.height = [&ground](double x, double z) { return ground.height(x, z); };
  field.zone = [&ground, colourOf](double x, double z) {
    const int zone = ground.zoneAt(x, z);
    return zone < 0 ? zone : (*colourOf)[static_cast<std::size_t>(zone)];
  };
  return field;
}

const render::GroundSurface& GroundSurfaceCache::surfaceFor(const render::CameraSpec& camera,
                                                           const render::RenderStyle& style) {
  const render::SurfaceSquare square = render::surfaceSquare(camera, style);
  if (!square_ || !(*square_ == square)) {
    surface_ = render::buildGroundSurface(field_, camera, style);
    square_ = square;
    ++builds_;
  } else {
    render::setShadowPlane(field_, camera.target[0], camera.target[2], surface_);
  }
  return surface_;
}

}  // namespace ridersim::pictures
