#include "render/scene_drawer.h"

#include <GL/gl.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/diagnostics.h"
#include "render/gl_matrix.h"

namespace ridersim::render {

namespace {

using SimTK::DecorativeGeometry;

// Tessellation at DecorativeGeometry resolution 1: smooth enough for a body filling a 1280x720 frame.
constexpr int kBaseSlices = 40;
// Wireframes are drawn from a coarser tessellation: at full density the wires merge into a surface.
constexpr double kWireframeResolution = 0.4;
// Arrow heads: a cone a third as wide as it is long.
constexpr double kArrowHeadWidthRatio = 1.0 / 3;

// Appearance inherited from enclosing Decorations; negative means "not specified".
struct Inherited {
  SimTK::Vec3 scale{1};
  SimTK::Vec3 color{-1};
  double opacity = 1;
  double lineThickness = -1;
  DecorativeGeometry::Representation representation = DecorativeGeometry::DrawDefault;
};

Inherited compose(const DecorativeGeometry& g, const Inherited& outer) {
  Inherited inner = outer;
  const SimTK::Vec3& s = g.getScaleFactors();
  for (int k = 0; k < 3; ++k) inner.scale[k] *= s[k] > 0 ? s[k] : 1;
  if (g.getColor()[0] >= 0) inner.color = g.getColor();
  if (g.getOpacity() >= 0) inner.opacity *= g.getOpacity();
  if (g.getLineThickness() > 0) inner.lineThickness = g.getLineThickness();
  if (g.getRepresentation() != DecorativeGeometry::DrawDefault) inner.representation = g.getRepresentation();
  return inner;
}

void place(const DecorativeGeometry& g, const SimTK::Transform& X_GParent, const Inherited& outer,
           const RenderStyle& style, double lineScale, std::vector<PlacedGeometry>& out) {
  const SimTK::Transform X_GD = X_GParent * g.getTransform();
  const Inherited own = compose(g, outer);
  if (SimTK::Decorations::isInstanceOf(g)) {
    const SimTK::Decorations& group = SimTK::Decorations::downcast(g);
    for (int i = 0; i < group.getNumDecorations(); ++i)
      place(group.getDecoration(i), X_GD, own, style, lineScale, out);
    return;
  }
  if (own.representation == DecorativeGeometry::Hide || own.opacity <= 0) return;
  PlacedGeometry item;
  item.geometry = g;
  item.X_GD = X_GD;
  item.scale = own.scale;
  item.color = own.color[0] >= 0 ? own.color : style.defaultColor;
  item.opacity = std::min(own.opacity, 1.0);
  item.lineWidth = (own.lineThickness > 0 ? own.lineThickness : style.lineWidth) * lineScale;
  item.representation =
      own.representation == DecorativeGeometry::DrawDefault ? DecorativeGeometry::DrawSurface : own.representation;
  out.push_back(std::move(item));
}

int slicesFor(double resolution) {
  const double factor = resolution > 0 ? resolution : 1;
  return std::max(8, static_cast<int>(std::lround(kBaseSlices * factor)));
}

void drawMesh(const TriangleMesh& mesh) {
  if (mesh.vertexCount() == 0) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, mesh.vertexCount());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Lines and points are drawn unlit in their own colour; lighting is restored afterwards.
class UnlitScope {
 public:
  UnlitScope() : wasLit_(glIsEnabled(GL_LIGHTING)) { glDisable(GL_LIGHTING); }
  ~UnlitScope() {
    if (wasLit_) glEnable(GL_LIGHTING);
  }
  UnlitScope(const UnlitScope&) = delete;
  UnlitScope& operator=(const UnlitScope&) = delete;

 private:
  GLboolean wasLit_;
};

// A frame whose y axis points along `direction` from `origin` (for cones and arrow heads).
SimTK::Transform alongY(const SimTK::Vec3& origin, const SimTK::Vec3& direction) {
  return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(direction), SimTK::YAxis), origin);
}

}  // namespace

std::vector<PlacedGeometry> placeSystemGeometry(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                                const RenderStyle& style, double lineScale) {
  SimTK::Array_<DecorativeGeometry> list;
  system.calcDecorativeGeometryAndAppend(state, SimTK::Stage::Topology, list);
  system.calcDecorativeGeometryAndAppend(state, SimTK::Stage::Position, list);
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  std::vector<PlacedGeometry> placed;
  placed.reserve(list.size());
  for (const DecorativeGeometry& g : list) {
    const int body = g.getBodyId();
    if (body < 0 || body >= matter.getNumBodies())
      throw std::logic_error("decoration on body " + std::to_string(body) + ", but the system has " +
                             std::to_string(matter.getNumBodies()) + " bodies");
    const SimTK::Transform& X_GB = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(body)).getBodyTransform(state);
    place(g, X_GB, Inherited{}, style, lineScale, placed);
  }
  return placed;
}

// Issues the OpenGL calls for one leaf decoration in its own frame D (the caller has multiplied the
// modelview matrix by X_GD and the scale factors).
class SceneDrawer::Dispatcher : public SimTK::DecorativeGeometryImplementation {
 public:
  Dispatcher(SceneDrawer& drawer, const PlacedGeometry& item, Mode mode)
      : drawer_(drawer), item_(item), mode_(mode) {}

  void implementPointGeometry(const SimTK::DecorativePoint& g) override {
    UnlitScope unlit;
    glPointSize(static_cast<GLfloat>(2 * item_.lineWidth));
    glBegin(GL_POINTS);
    glVertex3dv(&g.getPoint()[0]);
    glEnd();
  }

  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    UnlitScope unlit;
    glLineWidth(static_cast<GLfloat>(item_.lineWidth));
    glBegin(GL_LINES);
    glVertex3dv(&g.getPoint1()[0]);
    glVertex3dv(&g.getPoint2()[0]);
    glEnd();
  }

  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
    scaled(g.getHalfLengths(), drawer_.cube());
  }

  void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
    scaled({g.getRadius(), g.getHalfHeight(), g.getRadius()}, drawer_.unitShape(UnitShape::Cylinder, resolution(g)));
  }

  void implementCircleGeometry(const SimTK::DecorativeCircle& g) override {
    // A filled disc in the x-y plane, as Simbody's visualizer draws it.
    const int slices = slicesFor(resolution(g));
    glNormal3d(0, 0, 1);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(0, 0, 0);
    for (int i = 0; i <= slices; ++i) {
      const double a = 2 * SimTK::Pi * i / slices;
      glVertex3d(g.getRadius() * std::cos(a), g.getRadius() * std::sin(a), 0);
    }
    glEnd();
  }

  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
    scaled(SimTK::Vec3(g.getRadius()), drawer_.unitShape(UnitShape::Sphere, resolution(g)));
  }

  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override {
    scaled(g.getRadii(), drawer_.unitShape(UnitShape::Sphere, resolution(g)));
  }

  void implementFrameGeometry(const SimTK::DecorativeFrame& g) override {
    // Axes x, y, z in red, green, blue (the usual convention), whatever the geometry's colour.
    UnlitScope unlit;
    glLineWidth(static_cast<GLfloat>(item_.lineWidth));
    const double length = g.getAxisLength();
    glBegin(GL_LINES);
    for (int axis = 0; axis < 3; ++axis) {
      SimTK::Vec3 end(0);
      end[axis] = length;
      if (mode_ == Mode::Lit) glColor4d(axis == 0, axis == 1, axis == 2, item_.opacity);
      glVertex3d(0, 0, 0);
      glVertex3dv(&end[0]);
    }
    glEnd();
  }

  // Text needs a font rasteriser, which fixed-function OSMesa does not have; labels belong in the
  // report and plots instead, so text decorations are not drawn.
  void implementTextGeometry(const SimTK::DecorativeText&) override {}

  void implementMeshGeometry(const SimTK::DecorativeMesh& g) override { drawMesh(fromPolygonalMesh(g.getMesh())); }

  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile& g) override {
    try {
      drawMesh(fromPolygonalMesh(g.getMesh()));
    } catch (const std::exception& e) {
      throw InputError("geometry", "cannot load mesh file '" + g.getMeshFile() + "': " + e.what());
    }
  }

  void implementTorusGeometry(const SimTK::DecorativeTorus& g) override {
    drawMesh(torus(g.getTorusRadius(), g.getTubeRadius(), slicesFor(resolution(g))));
  }

  void implementArrowGeometry(const SimTK::DecorativeArrow& g) override {
    const SimTK::Vec3 shaft = g.getEndPoint() - g.getStartPoint();
    const double length = shaft.norm();
    if (length <= 0) return;
    const double tip = std::min(g.getTipLength(), length);
    const SimTK::Vec3 direction = shaft / length;
    const SimTK::Vec3 tipBase = g.getEndPoint() - tip * direction;
    {
      UnlitScope unlit;
      glLineWidth(static_cast<GLfloat>(item_.lineWidth));
      glBegin(GL_LINES);
      glVertex3dv(&g.getStartPoint()[0]);
      glVertex3dv(&tipBase[0]);
      glEnd();
    }
    if (tip > 0) placedCone(alongY(tipBase, direction), tip * kArrowHeadWidthRatio, tip, resolution(g));
  }

  void implementConeGeometry(const SimTK::DecorativeCone& g) override {
    placedCone(alongY(g.getOrigin(), g.getDirection()), g.getBaseRadius(), g.getHeight(), resolution(g));
  }

 private:
  // The geometry's resolution factor (<= 0 means the default, 1), coarser for wireframes.
  double resolution(const DecorativeGeometry& g) const {
    const double own = g.getResolution() > 0 ? g.getResolution() : 1;
    return item_.representation == DecorativeGeometry::DrawWireframe ? own * kWireframeResolution : own;
  }

  void scaled(const SimTK::Vec3& size, const TriangleMesh& mesh) {
    glPushMatrix();
    glScaled(size[0], size[1], size[2]);
    drawMesh(mesh);
    glPopMatrix();
  }

  void placedCone(const SimTK::Transform& X_DC, double radius, double height, double resolution) {
    glPushMatrix();
    glMultMatrix(Matrix4::fromTransform(X_DC));
    scaled({radius, height, radius}, drawer_.unitShape(UnitShape::Cone, resolution));
    glPopMatrix();
  }

  SceneDrawer& drawer_;
  const PlacedGeometry& item_;
  Mode mode_;
};

void SceneDrawer::draw(const PlacedGeometry& item, Mode mode) {
  glPushMatrix();
  glMultMatrix(Matrix4::fromTransform(item.X_GD));
  glScaled(item.scale[0], item.scale[1], item.scale[2]);
  if (mode == Mode::Lit) glColor4d(item.color[0], item.color[1], item.color[2], item.opacity);
  const GLenum polygonMode = item.representation == DecorativeGeometry::DrawWireframe ? GL_LINE
                             : item.representation == DecorativeGeometry::DrawPoints  ? GL_POINT
                                                                                      : GL_FILL;
  glPolygonMode(GL_FRONT_AND_BACK, polygonMode);
  glLineWidth(static_cast<GLfloat>(item.lineWidth));
  glPointSize(static_cast<GLfloat>(item.lineWidth));
  Dispatcher dispatcher(*this, item, mode);
  item.geometry.implementGeometry(dispatcher);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPopMatrix();
}

const TriangleMesh& SceneDrawer::unitShape(UnitShape shape, double resolution) {
  const int slices = slicesFor(resolution);
  const auto key = std::make_pair(shape, slices);
  auto it = unitShapes_.find(key);
  if (it == unitShapes_.end()) {
    TriangleMesh mesh = shape == UnitShape::Sphere     ? unitSphere(slices)
                        : shape == UnitShape::Cylinder ? unitCylinder(slices)
                                                       : unitCone(slices);
    it = unitShapes_.emplace(key, std::move(mesh)).first;
  }
  return it->second;
}

const TriangleMesh& SceneDrawer::cube() {
  if (cube_.vertexCount() == 0) cube_ = unitCube();
  return cube_;
}

}  // namespace ridersim::render
