#include "pictures/ground_field.h"

namespace ridersim::pictures {

render::SurfaceField surfaceFieldOf(const ground::GroundProfile& ground) {
  render::SurfaceField field;
  field.height = [&ground](double x, double z) { return ground.height(x, z); };
  field.zone = [&ground](double x, double z) { return ground.zoneAt(x, z); };
  return field;
}

}  // namespace ridersim::pictures
