#pragma once
// The 3D replay section of report.html: a WebGL view of the run drawn by three.js, with play/pause, a
// time scrub bar, the playing speed, the events on the time line and plots with the current time
// marked (the script is src/report/replay_viewer.js, compiled in). three.js is Debian's libjs-three
// (r111, a non-module build defining the global THREE), inlined into the page so that it works
// offline; the data are the run's (pictures/browser_replay.h), inlined as JSON.

#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace ridersim::report {

/// Where Debian's libjs-three installs three.js and its orbit controls.
inline constexpr const char* kThreeJsPath = "/usr/share/javascript/three/three.min.js";
inline constexpr const char* kOrbitControlsPath = "/usr/share/javascript/three/examples/js/controls/OrbitControls.js";

/// three.js and its orbit controls as one script, read from `threeJs` and `orbitControls`. The
/// controls are optional (the view then only follows the vehicle); without three.js there is no
/// replay: nothing is returned and `problem` says why.
std::optional<std::string> loadThreeJs(std::string& problem, const std::string& threeJs = kThreeJsPath,
                                       const std::string& orbitControls = kOrbitControlsPath);

/// Writes the replay's <section id="replay"> with `data` ({"scene": ..., "timeline": ...}) and the
/// scripts `threeJs` (from loadThreeJs) and the viewer's.
void writeReplaySection(std::ostringstream& html, const nlohmann::json& data, const std::string& threeJs);

}  // namespace ridersim::report
