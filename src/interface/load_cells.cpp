#include "interface/load_cells.h"

#include <cmath>

namespace ridersim::interface {

LoadCellReading readLoadCell(const SimTK::Vec3& point, const SimTK::Vec3& moment, const SimTK::Vec3& force) {
  LoadCellReading r;
  r.normal = -force[1];
  r.shear = SimTK::Vec3(force[0], 0, force[2]);
  // Moment about the point O of the surface right below `point`: M_O = M_P + (P - O) x F.
  const SimTK::Vec3 o(point[0], 0, point[2]);
  const SimTK::Vec3 m = moment + (point - o) % force;
  if (!(r.normal > 0)) {
    r.cop = SimTK::Vec3(0);
    r.freeMoment = m[1];
    return r;
  }
  // About C = O + c (c in the plane): M_C = M_O - c x F. Its in-plane part vanishes for
  // c_x = M_O,z / F_y and c_z = -M_O,x / F_y.
  const double cx = m[2] / force[1], cz = -m[0] / force[1];
  r.cop = o + SimTK::Vec3(cx, 0, cz);
  r.freeMoment = m[1] - (cz * force[0] - cx * force[2]);
  return r;
}

FootContact classifyFoot(const LoadCellReading& reading, const SoleOutline& sole, double mu) {
  FootContact f;
  f.lifting = !reading.loaded();
  if (f.lifting) return f;  // a pulled foot has no COP nor friction limit to compare with
  const SimTK::Vec3& c = reading.cop;
  f.tipping = c[0] < sole.heelX || c[0] > sole.toeX || std::abs(c[2] - sole.centreZ) > sole.halfWidth;
  f.sliding = reading.shear.norm() > mu * reading.normal;
  return f;
}

}  // namespace ridersim::interface
