#include "render/shape_description.h"

namespace ridersim::render {

namespace {

using Kind = ShapeDescription::Kind;

/// Fills the description from the geometry's own type (Simbody's double dispatch).
class Describer : public SimTK::DecorativeGeometryImplementation {
 public:
  explicit Describer(const SimTK::Vec3& scale) : scale_(scale) {}
  ShapeDescription shape;

  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override { set(Kind::Box, g.getHalfLengths()); }
  void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
    set(Kind::Cylinder, {g.getRadius(), g.getHalfHeight(), g.getRadius()});
  }
  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override { set(Kind::Ellipsoid, SimTK::Vec3(g.getRadius())); }
  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override { set(Kind::Ellipsoid, g.getRadii()); }
  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    shape.kind = Kind::Line;
    shape.from = scaled(g.getPoint1());
    shape.to = scaled(g.getPoint2());
  }
  void implementPointGeometry(const SimTK::DecorativePoint&) override {}
  void implementCircleGeometry(const SimTK::DecorativeCircle&) override {}
  void implementFrameGeometry(const SimTK::DecorativeFrame&) override {}
  void implementTextGeometry(const SimTK::DecorativeText&) override {}
  void implementMeshGeometry(const SimTK::DecorativeMesh&) override {}
  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override {}
  void implementTorusGeometry(const SimTK::DecorativeTorus&) override {}
  void implementArrowGeometry(const SimTK::DecorativeArrow&) override {}
  void implementConeGeometry(const SimTK::DecorativeCone&) override {}

 private:
  SimTK::Vec3 scaled(const SimTK::Vec3& v) const { return {v[0] * scale_[0], v[1] * scale_[1], v[2] * scale_[2]}; }
  void set(Kind kind, const SimTK::Vec3& size) {
    shape.kind = kind;
    shape.size = scaled(size);
  }
  SimTK::Vec3 scale_;
};

}  // namespace

ShapeDescription describeShape(const PlacedGeometry& item) {
  Describer describer(item.scale);
  item.geometry.implementGeometry(describer);
  return describer.shape;
}

}  // namespace ridersim::render
