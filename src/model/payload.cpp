#include "model/payload.h"

#include <cmath>

namespace ridersim::model {

namespace {
/// Bulk density of a packed bag [kg/m³], only for the size it is drawn at.
constexpr double kBagDensity = 300;
}  // namespace

SimTK::MobilizedBodyIndex attachPayload(Rig& rig, SimTK::MobilizedBody& parent, const SimTK::Vec3& station, double mass,
                                        bool onVehicle) {
  // A point mass at the body origin: no inertia of its own about its centre. Welded, it only adds to
  // the composite body it rides on, which has inertia.
  SimTK::Body::Rigid body(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(0)));
  const double half = 0.5 * std::cbrt(mass / kBagDensity);
  body.addDecoration(SimTK::Transform(), SimTK::DecorativeBrick(SimTK::Vec3(half)).setColor(SimTK::Vec3(0.55, 0.35, 0.15)));
  SimTK::MobilizedBody::Weld payload(parent, SimTK::Transform(station), body, SimTK::Transform());
  if (onVehicle) rig.addVehicleBody(payload.getMobilizedBodyIndex());
  return payload.getMobilizedBodyIndex();
}

}  // namespace ridersim::model
