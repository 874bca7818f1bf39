#pragma once
// Draws a list of placed Simbody decorations with fixed-function OpenGL into the current context.
// Used by Renderer; the OpenGL state it needs (matrices, lights) is set up there.

#include <map>
#include <utility>
#include <vector>

#include "core/simbody.h"
#include "render/render_style.h"
#include "render/triangle_mesh.h"

namespace ridersim::render {

/// One leaf decoration (never a Decorations composite) placed in Ground, with its appearance resolved
/// (defaults applied, composites' properties composed).
struct PlacedGeometry {
  SimTK::DecorativeGeometry geometry;  ///< the shape; its own transform, colour etc. are not used again
  SimTK::Transform X_GD;               ///< geometry frame D in Ground (X_GB * X_BD)
  SimTK::Vec3 scale{1};                ///< scale factors along D's axes (> 0)
  SimTK::Vec3 color{1};                ///< RGB in [0, 1]
  double opacity = 1;                  ///< in [0, 1]
  double lineWidth = 1;                ///< in buffer pixels
  SimTK::DecorativeGeometry::Representation representation = SimTK::DecorativeGeometry::DrawSurface;
};

/// Every decoration of `system` (Topology- and Position-stage) placed for `state`, which must be
/// realized to Stage::Position. `lineScale` converts DecorativeGeometry line thickness (output pixels)
/// to buffer pixels (the supersampling factor). Hidden geometry is left out.
std::vector<PlacedGeometry> placeSystemGeometry(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                                const RenderStyle& style, double lineScale);

/// Issues the OpenGL calls for placed geometry. Holds the unit meshes so that they are built once.
class SceneDrawer {
 public:
  enum class Mode {
    Lit,     ///< colours, lighting, opacity
    Shadow,  ///< silhouette only: colour, lighting and blending are set by the caller
  };

  /// Draws `item` with the current modelview matrix taken as the Ground frame.
  void draw(const PlacedGeometry& item, Mode mode);

 private:
  class Dispatcher;  // the SimTK::DecorativeGeometryImplementation that issues the calls
  enum class UnitShape { Sphere, Cylinder, Cone };
  /// The unit mesh of `shape` tessellated for a DecorativeGeometry resolution, built on first use.
  const TriangleMesh& unitShape(UnitShape shape, double resolution);
  const TriangleMesh& cube();

  std::map<std::pair<UnitShape, int>, TriangleMesh> unitShapes_;  // keyed by shape and slice count
  TriangleMesh cube_;
};

}  // namespace ridersim::render
