// Renderer speed: milliseconds per 1280x720 frame (render, PNG write) for every named view of the
// rider test scene, and with a drawn ground surface (a 10 % grade with a 3 cm kerb across it at 45°
// and a friction zone): the surface's build, its size and the frame. A benchmark, not a test: it is built with the tests but not registered with ctest.
//
//   render_bench [frames per view, default 10] [output folder for the last frame of each view]

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <fmt/format.h>

#include "render/png_io.h"
#include "render/renderer.h"
#include "test_scene.h"

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ridersim;
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const std::filesystem::path folder = argc > 2 ? argv[2] : std::filesystem::temp_directory_path();
  test::TestScene scene;
  const SimTK::Vec3 target(0, 0.9, 0);

  Clock::time_point start = Clock::now();
  render::Renderer renderer(1280, 720);
  const double setup = millisecondsSince(start);
  start = Clock::now();
  renderer.render(scene.system, scene.state, render::cameraForView("side", target));
  const double first = millisecondsSince(start);
  std::cout << fmt::format("1280x720, supersampling {}, {} bodies, {} frames per view\n", renderer.supersampling(),
                           scene.matter.getNumBodies(), frames)
            << fmt::format("context creation {:.1f} ms, first frame {:.1f} ms (shader compilation)\n", setup, first);

  double totalRender = 0, totalPng = 0;
  for (const std::string& view : render::knownViewNames()) {
    double renderMs = 0, pngMs = 0;
    const std::string path = (folder / ("render-bench-" + view + ".png")).string();
    for (int k = 0; k < frames; ++k) {
      scene.rightWheel.setOneQ(scene.state, 0, 0.1 * k);  // a new state each frame
      scene.leftWheel.setOneQ(scene.state, 0, 0.1 * k);
      start = Clock::now();
      const render::Image image = renderer.render(scene.system, scene.state, render::cameraForView(view, target));
      renderMs += millisecondsSince(start);
      start = Clock::now();
      render::writePng(image, path);
      pngMs += millisecondsSince(start);
    }
    std::cout << fmt::format("  {:<14} render {:6.1f} ms/frame, PNG {:5.1f} ms/frame  ({})\n", view,
                             renderMs / frames, pngMs / frames, path);
    totalRender += renderMs;
    totalPng += pngMs;
  }
  const int count = frames * static_cast<int>(render::knownViewNames().size());
  std::cout << fmt::format("mean: render {:.1f} ms + PNG {:.1f} ms = {:.1f} ms per 1280x720 snapshot\n",
                           totalRender / count, totalPng / count, (totalRender + totalPng) / count);

  render::SurfaceField ground;
  ground.height = [](double x, double z) { return 0.1 * std::max(0.0, x - 1) + (x + z >= 1.5 ? 0.03 : 0.0); };
  ground.zone = [](double x, double z) { return x > -1 && x < 0.5 && z > 0 ? 0 : -1; };
  for (const std::string& view : {std::string("side"), std::string("three-quarter")}) {
    const render::CameraSpec camera = render::cameraForView(view, target);
    start = Clock::now();
    render::GroundSurface surface;
    for (int k = 0; k < frames; ++k) surface = render::buildGroundSurface(ground, camera, render::RenderStyle{});
    const double buildMs = millisecondsSince(start) / frames;
    start = Clock::now();
    for (int k = 0; k < frames; ++k) renderer.render(scene.system, scene.state, camera, render::RenderStyle{}, &ground);
    const double frameMs = millisecondsSince(start) / frames;
    const std::string path = (folder / ("render-bench-ground-" + view + ".png")).string();
    render::writePng(renderer.render(scene.system, scene.state, camera, render::RenderStyle{}, &ground), path);
    std::cout << fmt::format("  ground {:<7} surface {} triangles, {} edge cells, built in {:.1f} ms; frame {:.1f} ms "
                             "with it  ({})\n", view, surface.triangleCount(), surface.edgeCells, buildMs, frameMs, path);
  }
  return 0;
}
