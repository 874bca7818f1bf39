#pragma once
// report.html: one self-contained page per run folder: the verdict, the key figures, the 3D replay, the
// plots, the snapshots, the film and the full summary. Nothing is linked: the style, the script, the
// images (PNG) and a film of at most kMaxEmbeddedFilmBytes are carried inside the page as data: URIs, so
// that report.html copied or mailed alone shows everything (a larger film is linked beside it, and the
// page says so).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ridersim::report {

/// Largest film carried inside the page [bytes]: base64 makes it a third larger, and a page much above
/// 10 MB opens slowly in a mail client or a browser tab. A larger film is linked (run.mp4 beside the page).
inline constexpr std::size_t kMaxEmbeddedFilmBytes = 8u << 20;

/// An image shown on the page, embedded from its file (a file that cannot be read is linked instead,
/// and a note says so).
struct ReportImage {
  std::string path;     ///< relative to the run folder (e.g. "plots/speed.png"); an absolute path
                        ///< inside the run folder is made relative
  std::string caption;  ///< shown under the image and as its alternative text
};

/// A film shown on the page with the browser's own player (an HTML5 <video> element).
struct ReportFilm {
  std::string path;     ///< relative to the run folder (e.g. "run.mp4"), as ReportImage::path
  std::string caption;  ///< shown under the player
  int width = 0, height = 0;  ///< [px]
  std::string poster;   ///< a PNG shown before the film plays (its first frame), as path; empty: none
};

/// The 3D replay of the run (report/replay_page.h): what it draws, as JSON, and three.js to draw it.
struct ReportReplay {
  nlohmann::json scene;   ///< the replay's data (pictures/replay_export.h)
  std::string threeJs;    ///< the three.js library's source, inlined into the page
};

/// A table of text cells shown on the page (a study's pass/fail table).
struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header
};

/// What the page shows, top to bottom.
struct HtmlReport {
  std::string title;
  /// A JSON object; nested objects appear as dotted keys ("controller.gains"), arrays of numbers or
  /// strings as comma-separated lists, other arrays as compact JSON.
  nlohmann::json summary = nlohmann::json::object();
  std::vector<ReportTable> tables;  ///< after the summary
  std::vector<ReportImage> plots;
  std::vector<ReportImage> snapshots;
  std::vector<ReportImage> eventSnapshots;  ///< snapshots at events, shown after those at times
  /// The run's film; none when it was not written (the notes say why).
  std::optional<ReportFilm> film;
  /// The run's 3D replay; none when switched off or three.js is missing (the notes say why).
  std::optional<ReportReplay> replay;
  /// Remarks for the reader, e.g. why plots are missing ("gnuplot not found").
  std::vector<std::string> notes;
};

/// `text` with &, <, >, " and ' replaced by character references.
std::string htmlEscape(const std::string& text);

/// The page as a string. Throws InputError (key "summary") if the summary is not a JSON object.
/// The images and the film are read from `runFolder` (absolute paths inside it are made relative).
std::string renderHtml(const HtmlReport& report, const std::string& runFolder);

/// Writes `runFolder`/report.html (replacing it only when complete) and returns its path.
/// Throws IoError naming report.html if it cannot be written, and InputError as renderHtml().
std::string writeHtmlReport(const HtmlReport& report, const std::string& runFolder);

}  // namespace ridersim::report
