#include "report/replay_page.h"

#include <fstream>

#include "report/replay_viewer_js.h"

namespace ridersim::report {

namespace {

std::optional<std::string> readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return in.bad() ? std::nullopt : std::optional<std::string>(text.str());
}

/// `text` safe inside a <script> element: "</" would end the element early (for "</script>"), and
/// "<\/" means the same in JavaScript strings, regular expressions and JSON.
std::string scriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

constexpr const char* kReplayStyle = R"(
#replay .replay-view canvas { width: 100%; max-width: 960px; display: block; background: #eef2f8; border: 1px solid #ddd; }
#replay .replay-controls { display: flex; gap: 0.6rem; align-items: flex-start; max-width: 960px; margin: 0.4rem 0 0.6rem; }
#replay .replay-track { flex: 1; }
#replay .replay-scrub { width: 100%; margin: 0; }
#replay .replay-time { font-family: ui-monospace, monospace; min-width: 11em; }
#replay .replay-events { position: relative; height: 14px; margin: 0 8px; }
#replay .replay-event { position: absolute; top: 0; width: 10px; height: 14px; margin-left: -5px; padding: 0;
                        border: none; background: #b3261e; cursor: pointer; }
#replay .replay-plots { display: flex; flex-wrap: wrap; gap: 0.6rem; }
#replay .replay-plot { border: 1px solid #e3e3e3; cursor: crosshair; }
#replay .replay-error { color: #b3261e; }
)";

}  // namespace

std::optional<std::string> loadThreeJs(std::string& problem, const std::string& threeJs, const std::string& orbitControls) {
  std::optional<std::string> three = readText(threeJs);
  if (!three) {
    problem = "no 3D replay: three.js ('" + threeJs + "') cannot be read; install it (Debian: apt install libjs-three)";
    return std::nullopt;
  }
  if (const std::optional<std::string> controls = readText(orbitControls)) *three += "\n" + *controls;
  return three;
}

void writeReplaySection(std::ostringstream& html, const nlohmann::json& data, const std::string& threeJs) {
  html << "<section id=\"replay\">\n<h2>3D replay</h2>\n<style>" << kReplayStyle << "</style>\n"
       << "<div class=\"replay-view\"><canvas class=\"replay-canvas\" width=\"960\" height=\"540\"></canvas></div>\n"
       << "<div class=\"replay-controls\"><button class=\"replay-play\" type=\"button\">Play</button>"
       // The event marks lie under the scrub bar, on the same width, so that a mark is where its time is.
       << "<div class=\"replay-track\"><input class=\"replay-scrub\" type=\"range\" min=\"0\" max=\"0\" step=\"1\" "
          "value=\"0\" aria-label=\"time\"><div class=\"replay-events\" title=\"events (events.csv): click to go there\">"
          "</div></div>"
       << "<label>speed <select class=\"replay-speed\"><option value=\"0.1\">0.1×</option><option value=\"0.25\">0.25×</option>"
       << "<option value=\"0.5\">0.5×</option><option value=\"1\" selected>1×</option><option value=\"2\">2×</option></select></label>"
       << "<span class=\"replay-time\"></span></div>\n"
       << "<p class=\"replay-help\">Drag to turn the view, wheel to zoom; click a plot or an event mark to go to its time.</p>\n"
       << "<div class=\"replay-plots\"></div>\n"
       << "<script type=\"application/json\" id=\"ridersim-replay-data\">" << scriptSafe(data.dump()) << "</script>\n"
       << "<script>" << scriptSafe(threeJs) << "</script>\n"
       << "<script>" << scriptSafe(kReplayViewerJs) << "</script>\n</section>\n";
}

}  // namespace ridersim::report
