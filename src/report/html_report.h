#pragma once
// report.html: one self-contained page per run folder (no external CSS, scripts or fonts) with the
// run's summary table, its plots, its snapshots and its film, linked by paths relative to the folder so that
// the folder can be moved or archived whole.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ridersim::report {

/// An image shown on the page.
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
  /// Remarks for the reader, e.g. why plots are missing ("gnuplot not found").
  std::vector<std::string> notes;
};

/// `text` with &, <, >, " and ' replaced by character references.
std::string htmlEscape(const std::string& text);

/// The page as a string. Throws InputError (key "summary") if the summary is not a JSON object.
/// `runFolder` is used only to make absolute image paths relative.
std::string renderHtml(const HtmlReport& report, const std::string& runFolder);

/// Writes `runFolder`/report.html (replacing it only when complete) and returns its path.
/// Throws IoError naming report.html if it cannot be written, and InputError as renderHtml().
std::string writeHtmlReport(const HtmlReport& report, const std::string& runFolder);

}  // namespace ridersim::report
