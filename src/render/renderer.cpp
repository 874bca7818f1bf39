#include "render/renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/diagnostics.h"
#include "render/gl_matrix.h"
#include "render/lights.h"
#include "render/offscreen_context.h"
#include "render/scene_drawer.h"

namespace ridersim::render {

namespace {

constexpr GLfloat kShininess = 24.0f;
// Grid lines are drawn this much wider than a hairline, in output pixels (major lines a bit more).
constexpr double kMinorGridWidth = 1.0;
constexpr double kMajorGridWidth = 1.6;

void checkColor(const SimTK::Vec3& c, const std::string& name) {
  for (int k = 0; k < 3; ++k)
    if (!(c[k] >= 0 && c[k] <= 1))
      throw InputError("style", name + " must have components in [0, 1]");
}

// Directional key light from style.lightDirection, a weaker fill light from the opposite side, both
// fixed in Ground (the modelview matrix must hold the view matrix when this is called).
void setUpLights(const RenderStyle& style) {
  const SimTK::Vec3 key = style.lightDirection.normalize();
  const GLfloat keyPosition[4] = {GLfloat(key[0]), GLfloat(key[1]), GLfloat(key[2]), 0};
  const SimTK::Vec3 fill = fillDirection(key);
  const GLfloat fillPosition[4] = {GLfloat(fill[0]), GLfloat(fill[1]), GLfloat(fill[2]), 0};
  const GLfloat keyDiffuse[4] = {kKeyDiffuse, kKeyDiffuse, kKeyDiffuse, 1};
  const GLfloat keySpecular[4] = {kKeySpecular, kKeySpecular, kKeySpecular, 1};
  const GLfloat fillDiffuse[4] = {kFillDiffuse, kFillDiffuse, kFillDiffuse, 1};
  const GLfloat none[4] = {0, 0, 0, 1};
  const GLfloat ambient[4] = {kAmbient, kAmbient, kAmbient, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, keyPosition);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, keyDiffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, keySpecular);
  glLightfv(GL_LIGHT1, GL_POSITION, fillPosition);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fillDiffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // open meshes and discs are lit from both sides
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat specular[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, kShininess);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_NORMALIZE);  // scale factors stretch the normals
}

void setFog(const SimTK::Vec3& color, double start, double end);

// Linear fog toward the background colour: distant things fade, which reads as depth.
void setUpDepthCue(const RenderStyle& style, double targetDistance) {
  if (!style.depthCue) {
    glDisable(GL_FOG);
    return;
  }
  setFog(style.background, style.depthCueStart * targetDistance, style.depthCueEnd * targetDistance);
}

// OpenGL computes fog at the vertices, so the ground and its grid lines are cut into tiles a major
// grid cell wide; one large quad would be fogged uniformly by its far corners.
struct GroundTiling {
  double cx = 0, cz = 0;  // centre, on a grid line [m]
  double tile = 1;        // tile width [m]
  int tiles = 1;          // tiles on each side of the centre
};

// The ground reaches past the end of the depth cue (groundReach), so that it fades into the background
// instead of ending at a visible edge.
GroundTiling groundTiling(const RenderStyle& style, const CameraSpec& camera) {
  const double reach = groundReach(style, camera);
  GroundTiling t;
  t.tile = style.gridSpacing * std::max(style.majorGridEvery, 1);
  t.cx = std::round(camera.target[0] / t.tile) * t.tile;
  t.cz = std::round(camera.target[2] / t.tile) * t.tile;
  t.tiles = std::max(1, static_cast<int>(std::ceil(reach / t.tile)));
  return t;
}

// Linear fog of `color` from start to end metres from the eye.
void setFog(const SimTK::Vec3& color, double start, double end) {
  const GLfloat c[4] = {GLfloat(color[0]), GLfloat(color[1]), GLfloat(color[2]), 1};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogfv(GL_FOG_COLOR, c);
  glFogf(GL_FOG_START, GLfloat(start));
  glFogf(GL_FOG_END, GLfloat(end));
}

// One grid line along x (alongX) or z at `at`, cut at the tile edges. Segments farther than
// `visibleRange` from the eye are left out: they have faded into the ground colour, which differs from
// the fogged ground beyond (they would draw a grey band along the horizon).
void gridLine(const GroundTiling& t, double y, double at, bool alongX, const SimTK::Vec3& eye, double visibleRange) {
  for (int k = -t.tiles; k < t.tiles; ++k) {
    const double a = k * t.tile, b = (k + 1) * t.tile;
    const SimTK::Vec3 p = alongX ? SimTK::Vec3(t.cx + a, y, at) : SimTK::Vec3(at, y, t.cz + a);
    const SimTK::Vec3 q = alongX ? SimTK::Vec3(t.cx + b, y, at) : SimTK::Vec3(at, y, t.cz + b);
    if (std::min((p - eye).norm(), (q - eye).norm()) > visibleRange) continue;
    glVertex3dv(&p[0]);
    glVertex3dv(&q[0]);
  }
}

// Grid lines at multiples of the spacing, so that the grid stays fixed in Ground as the target moves.
// They fade into the ground colour before the ground itself fades into the background, which keeps
// the far grid from turning into moire.
void drawGridLines(const RenderStyle& style, const GroundTiling& t, const CameraSpec& camera, double lineScale) {
  const double targetDistance = (camera.target - camera.eye).norm();
  double visibleRange = std::numeric_limits<double>::infinity();
  if (style.depthCue) {
    setFog(style.groundColor, style.gridFadeStart * targetDistance, style.gridFadeEnd * targetDistance);
    visibleRange = style.gridFadeEnd * targetDistance;
  }
  const int perTile = std::max(style.majorGridEvery, 1);
  const int lines = t.tiles * perTile;
  for (bool major : {false, true}) {
    const SimTK::Vec3& c = major ? style.majorGridColor : style.gridColor;
    glColor3d(c[0], c[1], c[2]);
    glLineWidth(GLfloat((major ? kMajorGridWidth : kMinorGridWidth) * lineScale));
    glBegin(GL_LINES);
    for (int k = -lines; k <= lines; ++k) {
      if ((k % perTile == 0) != major) continue;
      gridLine(t, style.groundHeight, t.cz + k * style.gridSpacing, true, camera.eye, visibleRange);
      gridLine(t, style.groundHeight, t.cx + k * style.gridSpacing, false, camera.eye, visibleRange);
    }
    glEnd();
  }
  if (style.depthCue) setFog(style.background, style.depthCueStart * targetDistance, style.depthCueEnd * targetDistance);
}

// The ground square around the target, marked 1 in the stencil buffer so that shadows fall only on it.
void drawGround(const RenderStyle& style, const CameraSpec& camera, double lineScale) {
  glDisable(GL_LIGHTING);
  const GroundTiling t = groundTiling(style, camera);
  const double y = style.groundHeight;
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  // Pushed back in depth so that grid lines and shadows on the same plane win.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1, 1);
  glColor3d(style.groundColor[0], style.groundColor[1], style.groundColor[2]);
  glBegin(GL_QUADS);
  for (int i = -t.tiles; i < t.tiles; ++i) {
    for (int j = -t.tiles; j < t.tiles; ++j) {
      const double x0 = t.cx + i * t.tile, x1 = x0 + t.tile, z0 = t.cz + j * t.tile, z1 = z0 + t.tile;
      glVertex3d(x0, y, z0);
      glVertex3d(x0, y, z1);
      glVertex3d(x1, y, z1);
      glVertex3d(x1, y, z0);
    }
  }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_STENCIL_TEST);
  drawGridLines(style, t, camera, lineScale);
}

// Segments of `lines` (endpoints in pairs) nearer than `visibleRange` to the eye, as GL_LINES.
void drawSegments(const std::vector<SimTK::Vec3>& lines, const SimTK::Vec3& eye, double visibleRange) {
  glBegin(GL_LINES);
  for (std::size_t k = 0; k + 1 < lines.size(); k += 2) {
    if (std::min((lines[k] - eye).norm(), (lines[k + 1] - eye).norm()) > visibleRange) continue;
    glVertex3dv(&lines[k][0]);
    glVertex3dv(&lines[k + 1][0]);
  }
  glEnd();
}

// A ground surface (ground_surface.h), marked 1 in the stencil buffer like the flat ground, its grid
// lines faded as the flat ground's, and its sharp edges outlined.
void drawSurface(const GroundSurface& surface, const RenderStyle& style, const CameraSpec& camera, double lineScale) {
  glDisable(GL_LIGHTING);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(1, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, surface.positions.data());
  glColorPointer(3, GL_FLOAT, 0, surface.colors.data());
  const GLsizei vertices = static_cast<GLsizei>(surface.positions.size() / 3);
  // Where a refined cell meets a coarse one, the rasteriser can leave single-pixel cracks along the
  // T-junctions; the triangles' outlines, in their own colours, drawn first, fill them.
  glDisable(GL_LINE_SMOOTH);
  glLineWidth(1);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glDrawArrays(GL_TRIANGLES, 0, vertices);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_LINE_SMOOTH);
  glDrawArrays(GL_TRIANGLES, 0, vertices);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_STENCIL_TEST);

  const double targetDistance = (camera.target - camera.eye).norm();
  double visibleRange = std::numeric_limits<double>::infinity();
  if (style.depthCue) {
    setFog(style.groundColor, style.gridFadeStart * targetDistance, style.gridFadeEnd * targetDistance);
    visibleRange = style.gridFadeEnd * targetDistance;
  }
  for (bool major : {false, true}) {
    const SimTK::Vec3& c = major ? style.majorGridColor : style.gridColor;
    glColor3d(c[0], c[1], c[2]);
    glLineWidth(GLfloat((major ? kMajorGridWidth : kMinorGridWidth) * lineScale));
    drawSegments(major ? surface.majorLines : surface.minorLines, camera.eye, visibleRange);
  }
  if (style.depthCue) setFog(style.background, style.depthCueStart * targetDistance, style.depthCueEnd * targetDistance);
  glColor3d(style.edgeColor[0], style.edgeColor[1], style.edgeColor[2]);
  glLineWidth(GLfloat(kMajorGridWidth * lineScale));
  drawSegments(surface.edgeLines, camera.eye, std::numeric_limits<double>::infinity());
}

// Projects Ground points along the light direction L onto the plane through p0 with normal n:
// p' = p - L (n·p - n·p0) / (n·L). For the level plane y = h: p' = p - L (p_y - h) / L_y.
Matrix4 planarShadowMatrix(const SimTK::Vec3& L, const SimTK::Vec3& p0, const SimTK::Vec3& n) {
  const double nL = SimTK::dot(n, L), d = SimTK::dot(n, p0);
  Matrix4 m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = (r == c ? 1.0 : 0.0) - L[r] * n[c] / nL;
    m(r, 3) = L[r] * d / nL;
  }
  m(3, 3) = 1;
  return m;
}

// Darkens the ground under every geometry, once per pixel however many shadows overlap (the stencil
// goes from 1, ground, to 2 at the first shadow fragment).
void drawShadows(const std::vector<PlacedGeometry>& items, const RenderStyle& style, const SimTK::Vec3& planePoint,
                 const SimTK::Vec3& planeNormal, SceneDrawer& drawer) {
  const SimTK::Vec3 light = style.lightDirection.normalize();
  // Light at or below the horizon of the plane: shadows would run to infinity.
  if (SimTK::dot(light, planeNormal) < 0.05) return;
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);  // on the ground plane by construction; later geometry covers them
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColor4d(0, 0, 0, style.shadowOpacity);
  glPushMatrix();
  glMultMatrix(planarShadowMatrix(light, planePoint, planeNormal));
  for (const PlacedGeometry& item : items) drawer.draw(item, SceneDrawer::Mode::Shadow);
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

// Opaque geometry first; then translucent geometry from far to near, blended and without writing
// depth, so that what is behind it shows through.
void drawGeometry(std::vector<PlacedGeometry>& items, const CameraSpec& camera, SceneDrawer& drawer) {
  glEnable(GL_LIGHTING);
  const auto translucent = std::stable_partition(items.begin(), items.end(),
                                                 [](const PlacedGeometry& g) { return g.opacity >= 1; });
  for (auto it = items.begin(); it != translucent; ++it) drawer.draw(*it, SceneDrawer::Mode::Lit);
  std::stable_sort(translucent, items.end(), [&](const PlacedGeometry& a, const PlacedGeometry& b) {
    return (a.X_GD.p() - camera.eye).normSqr() > (b.X_GD.p() - camera.eye).normSqr();
  });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (auto it = translucent; it != items.end(); ++it) drawer.draw(*it, SceneDrawer::Mode::Lit);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

// Averages factor x factor blocks of the OpenGL buffer (row 0 at the bottom) into an image with row 0
// at the top.
Image downsample(const std::vector<std::uint8_t>& buffer, int width, int height, int factor) {
  Image image(width, height);
  const std::size_t bufferWidth = static_cast<std::size_t>(width) * factor;
  const std::size_t bufferHeight = static_cast<std::size_t>(height) * factor;
  const unsigned samples = static_cast<unsigned>(factor * factor);
  std::uint8_t* out = image.bytes().data();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int j = 0; j < factor; ++j) {
        const std::size_t row = bufferHeight - 1 - (static_cast<std::size_t>(y) * factor + j);
        const std::uint8_t* p = buffer.data() + (row * bufferWidth + static_cast<std::size_t>(x) * factor) * 4;
        for (int i = 0; i < factor; ++i, p += 4)
          for (int k = 0; k < 3; ++k) sum[k] += p[k];
      }
      for (int k = 0; k < 3; ++k) *out++ = static_cast<std::uint8_t>((sum[k] + samples / 2) / samples);
      *out++ = 255;
    }
  }
  return image;
}

}  // namespace

void validateStyle(const RenderStyle& style) {
  checkColor(style.background, "background");
  checkColor(style.defaultColor, "default colour");
  checkColor(style.groundColor, "ground colour");
  checkColor(style.gridColor, "grid colour");
  checkColor(style.majorGridColor, "major grid colour");
  for (const SimTK::Vec3& c : style.zoneColors) checkColor(c, "zone colour");
  checkColor(style.edgeColor, "edge colour");
  if (!(style.gridSpacing > 0)) throw InputError("style", "the grid spacing must be > 0 m");
  if (!(style.groundHalfSize > 0)) throw InputError("style", "the ground size must be > 0 m");
  if (!(style.shadowOpacity >= 0 && style.shadowOpacity <= 1))
    throw InputError("style", "the shadow opacity must be in [0, 1]");
  if (style.lightDirection.norm() < 1e-12) throw InputError("style", "the light direction must not be zero");
  if (style.depthCue && !(style.depthCueStart >= 0 && style.depthCueEnd > style.depthCueStart &&
                          style.gridFadeStart >= 0 && style.gridFadeEnd > style.gridFadeStart))
    throw InputError("style", "the depth cue and grid fade must satisfy 0 <= start < end");
  if (!(style.lineWidth > 0)) throw InputError("style", "the line width must be > 0 pixels");
}

Renderer::Renderer(int width, int height, int supersampling)
    : width_(width), height_(height), supersampling_(supersampling) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw InputError("resolution", "the image size must be between 1x1 and " + std::to_string(kMaxSize) + "x" +
                                       std::to_string(kMaxSize) + " pixels, got " + std::to_string(width) + "x" +
                                       std::to_string(height));
  if (supersampling < 1 || supersampling > kMaxSupersampling)
    throw InputError("supersampling", "the supersampling factor must be an integer in [1, " +
                                          std::to_string(kMaxSupersampling) + "], got " +
                                          std::to_string(supersampling));
  while (supersampling_ > 1 && std::max(width, height) * supersampling_ > OffscreenContext::maxSize())
    --supersampling_;
  context_ = std::make_unique<OffscreenContext>(width * supersampling_, height * supersampling_);
  drawer_ = std::make_unique<SceneDrawer>();
}

Renderer::~Renderer() = default;

Image Renderer::render(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
                       const RenderStyle& style, const SurfaceField* ground) {
  if (!ground) return draw(system, state, camera, style, nullptr);
  validateCamera(camera);  // before sampling: a grid spacing of 0 would never end
  validateStyle(style);
  const GroundSurface surface = buildGroundSurface(*ground, camera, style);
  return draw(system, state, camera, style, &surface);
}

Image Renderer::render(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
                       const RenderStyle& style, const GroundSurface& ground) {
  return draw(system, state, camera, style, &ground);
}

Image Renderer::draw(const SimTK::MultibodySystem& system, const SimTK::State& state, const CameraSpec& camera,
                     const RenderStyle& style, const GroundSurface* ground) {
  validateCamera(camera);
  validateStyle(style);
  if (state.getSystemStage() < SimTK::Stage::Position) system.realize(state, SimTK::Stage::Position);
  std::vector<PlacedGeometry> items = placeSystemGeometry(system, state, style, supersampling_);

  context_->makeCurrent();
  const int bufferWidth = context_->width(), bufferHeight = context_->height();
  glViewport(0, 0, bufferWidth, bufferHeight);
  glClearColor(GLfloat(style.background[0]), GLfloat(style.background[1]), GLfloat(style.background[2]), 1);
  glClearDepth(1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  glMatrixMode(GL_PROJECTION);
  glLoadMatrix(perspectiveMatrix(camera.verticalFieldOfView, double(width_) / height_, camera.nearDistance,
                                 camera.farDistance));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrix(lookAtMatrix(camera.eye, camera.target, camera.up));
  setUpLights(style);
  setUpDepthCue(style, (camera.target - camera.eye).norm());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_LINE_SMOOTH);

  if (style.drawGround && ground) {
    const GroundSurface& surface = *ground;
    drawSurface(surface, style, camera, supersampling_);
    if (style.shadows && SimTK::dot(camera.eye - surface.shadowPoint, surface.shadowNormal) > 0)
      drawShadows(items, style, surface.shadowPoint, surface.shadowNormal, *drawer_);
  } else if (style.drawGround) {
    drawGround(style, camera, supersampling_);
    if (style.shadows && camera.eye[1] > style.groundHeight)
      drawShadows(items, style, SimTK::Vec3(0, style.groundHeight, 0), SimTK::Vec3(0, 1, 0), *drawer_);
  }
  drawGeometry(items, camera, *drawer_);
  glFinish();
  return downsample(context_->pixels(), width_, height_, supersampling_);
}

}  // namespace ridersim::render
