ridersim_library(render LINKS core
  SOURCES camera.cpp ground_surface.cpp image.cpp offscreen_context.cpp png_io.cpp renderer.cpp scene_drawer.cpp
          triangle_mesh.cpp shape_description.cpp)
# OSMesa alone provides OpenGL (never libGL/GLU/glut: see offscreen_context.h).
target_link_libraries(ridersim_render PUBLIC PkgConfig::OSMESA PNG::PNG)
