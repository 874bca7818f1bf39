#include "report/html_report.h"

#include "report/base64.h"
#include "report/key_figures.h"
#include "report/output_file.h"
#include "report/replay_page.h"
#include "report/run_verdict.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/diagnostics.h"

namespace ridersim::report {

namespace {

// Inline style sheet: the page must stand alone.
constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 2rem auto;
       max-width: 1200px; padding: 0 1rem; color: #222; background: #fafafa; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.2rem; border-bottom: 1px solid #ddd; padding-bottom: 0.3rem; margin-top: 2rem; }
table { border-collapse: collapse; font-size: 0.92rem; }
th, td { text-align: left; padding: 0.25rem 0.9rem 0.25rem 0; border-bottom: 1px solid #eee;
         vertical-align: top; }
th { font-weight: 600; color: #444; white-space: nowrap; }
td { font-family: ui-monospace, "DejaVu Sans Mono", monospace; }
.gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(460px, 1fr)); gap: 1.2rem; }
figure { margin: 0; background: #fff; border: 1px solid #e3e3e3; border-radius: 4px; padding: 0.5rem; }
figure img { width: 100%; height: auto; display: block; }
.film { display: inline-block; }
.film video { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 0.88rem; color: #555; margin-top: 0.4rem; }
.notes li { color: #8a4b00; }
.verdict { background: #fff; border: 1px solid #ccc; border-left: 6px solid #2a7d2a; border-radius: 4px;
           padding: 0.6rem 1rem; margin-top: 1rem; }
.verdict.alert { border-left-color: #b3261e; }
.verdict h2 { border: none; margin: 0.2rem 0 0.5rem; }
details > summary { cursor: pointer; font-size: 1.2rem; margin-top: 2rem; }
.figure-tables { display: flex; flex-wrap: wrap; gap: 0 3rem; align-items: flex-start; }
.figures .value { text-align: right; padding-right: 0.3rem; }
.figures td.unit { font-family: inherit; color: #555; padding-right: 2rem; }
)";

// Nested objects become dotted keys; scalars and arrays become one table row each.
void flatten(const nlohmann::json& value, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& rows);

std::string scalarText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_null()) return "null";
  return v.dump();
}

std::string valueText(const nlohmann::json& v) {
  if (!v.is_array()) return scalarText(v);
  std::string out;
  for (const nlohmann::json& item : v) {
    if (item.is_structured()) return v.dump();  // arrays of arrays or objects: compact JSON
    out += (out.empty() ? "" : ", ") + scalarText(item);
  }
  return out;
}

void flatten(const nlohmann::json& value, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& rows) {
  if (value.is_object() && !value.empty()) {
    for (auto it = value.begin(); it != value.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), rows);
    return;
  }
  rows.emplace_back(prefix, value.is_object() ? "{}" : valueText(value));
}

// A relative URL for a file path: absolute paths inside the run folder are made relative, and every
// byte outside the unreserved set (and '/') is percent-encoded.
std::string relativeUrl(const std::string& path, const std::string& runFolder) {
  std::filesystem::path p(path);
  if (p.is_absolute()) p = p.lexically_relative(std::filesystem::absolute(runFolder));
  std::string out;
  for (unsigned char c : p.generic_string()) {
    if (std::isalnum(c) || std::strchr("-._~/", c))
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

/// The bytes of `path` (relative to the run folder, or absolute), or nothing if it cannot be read.
std::optional<std::string> fileBytes(const std::string& path, const std::string& runFolder) {
  const std::filesystem::path p(path);
  std::ifstream in(p.is_absolute() ? p : std::filesystem::path(runFolder) / p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return bytes.str();
}

/// How the page refers to a file: its bytes as a data: URI, or, if it cannot be read or is larger than
/// `maxBytes`, its relative URL (with a note for the reader).
std::string fileSource(const std::string& path, const char* mime, const std::string& runFolder, std::size_t maxBytes,
                       std::vector<std::string>& notes) {
  const std::optional<std::string> bytes = fileBytes(path, runFolder);
  const std::string url = relativeUrl(path, runFolder);
  if (!bytes) {
    notes.push_back(fmt::format("'{}' could not be read when the page was written: it is linked, not embedded", url));
    return url;
  }
  if (bytes->size() > maxBytes) {
    notes.push_back(fmt::format("'{}' ({:.1f} MB) is larger than the {:.0f} MB carried inside the page: it is linked, "
                                "so keep it beside report.html",
                                url, bytes->size() / 1048576.0, maxBytes / 1048576.0));
    return url;
  }
  return dataUri(mime, *bytes);
}

/// Largest image embedded in the page [bytes]: far above any plot or snapshot the run draws.
constexpr std::size_t kMaxEmbeddedImageBytes = 32u << 20;

void writeGallery(std::ostringstream& html, const std::string& heading, const std::vector<ReportImage>& images,
                  const std::string& runFolder, std::vector<std::string>& notes) {
  if (images.empty()) return;
  html << "<section>\n<h2>" << htmlEscape(heading) << "</h2>\n<div class=\"gallery\">\n";
  for (const ReportImage& image : images) {
    const std::string source = fileSource(image.path, "image/png", runFolder, kMaxEmbeddedImageBytes, notes);
    const std::string caption = htmlEscape(image.caption);
    html << "<figure><img src=\"" << htmlEscape(source) << "\" alt=\"" << caption << "\" title=\""
         << htmlEscape(relativeUrl(image.path, runFolder)) << "\"><figcaption>" << caption << "</figcaption></figure>\n";
  }
  html << "</div>\n</section>\n";
}

// The film at its own size (or the page's width, if narrower), with its first frame as the poster; the
// link is for browsers without a player for H.264.
void writeFilmSection(std::ostringstream& html, const ReportFilm& film, const std::string& runFolder,
                      std::vector<std::string>& notes) {
  const std::string source = htmlEscape(fileSource(film.path, "video/mp4", runFolder, kMaxEmbeddedFilmBytes, notes));
  const std::string caption = htmlEscape(film.caption);
  html << "<section>\n<h2>Film</h2>\n<figure class=\"film\"><video controls preload=\"metadata\" src=\"" << source
       << "\" width=\"" << film.width << "\" height=\"" << film.height << "\"";
  if (!film.poster.empty())
    html << " poster=\"" << htmlEscape(fileSource(film.poster, "image/png", runFolder, kMaxEmbeddedImageBytes, notes)) << "\"";
  html << "><a href=\"" << source << "\">" << caption << "</a></video><figcaption>" << caption
       << "</figcaption></figure>\n</section>\n";
}

// The peaks a reader compares between runs, to three significant figures, after the verdict: the run's
// beside the joints'.
void writeKeyFigures(std::ostringstream& html, const std::vector<KeyFigure>& figures, const std::vector<JointFigure>& joints) {
  if (figures.empty() && joints.empty()) return;
  html << "<section class=\"figures\" id=\"key-figures\">\n<h2>Key figures</h2>\n<div class=\"figure-tables\">\n";
  if (!figures.empty()) {
    html << "<table>\n";
    for (const KeyFigure& f : figures)
      html << "<tr><th>" << htmlEscape(f.label) << "</th><td class=\"value\">" << htmlEscape(f.value)
           << "</td><td class=\"unit\">" << htmlEscape(f.unit) << "</td></tr>\n";
    html << "</table>\n";
  }
  if (!joints.empty()) {
    html << "<table>\n<tr><th>peak joint loads</th><th class=\"value\">force [N]</th><th class=\"value\">moment [N·m]</th></tr>\n";
    for (const JointFigure& j : joints)
      html << "<tr><th>" << htmlEscape(j.joint) << "</th><td class=\"value\">" << htmlEscape(j.force)
           << "</td><td class=\"value\">" << htmlEscape(j.moment) << "</td></tr>\n";
    html << "</table>\n";
  }
  html << "</div>\n</section>\n";
}

// The run's verdict (report/run_verdict.h), first on the page: the same lines the terminal shows.
void writeVerdictCard(std::ostringstream& html, const RunVerdict& verdict) {
  const bool alert = verdict.fell || (verdict.safetyOn && !verdict.triggered);
  html << "<section class=\"verdict" << (alert ? " alert" : "") << "\" id=\"verdict\">\n<h2>"
       << htmlEscape(verdict.headline) << "</h2>\n<table>\n";
  for (const auto& [label, finding] : verdict.findings)
    html << "<tr><th>" << htmlEscape(label) << "</th><td>" << htmlEscape(finding) << "</td></tr>\n";
  html << "</table>\n</section>\n";
}

}  // namespace

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

void writeTable(std::ostringstream& html, const ReportTable& t) {
  html << "<section>\n<h2>" << htmlEscape(t.title) << "</h2>\n<table>\n<tr>";
  for (const std::string& cell : t.header) html << "<th>" << htmlEscape(cell) << "</th>";
  html << "</tr>\n";
  for (const std::vector<std::string>& row : t.rows) {
    html << "<tr>";
    for (const std::string& cell : row) html << "<td>" << htmlEscape(cell) << "</td>";
    html << "</tr>\n";
  }
  html << "</table>\n</section>\n";
}

}  // namespace

std::string renderHtml(const HtmlReport& report, const std::string& runFolder) {
  if (!report.summary.is_object())
    throw InputError("summary", "the report summary must be a JSON object, got " +
                                    std::string(report.summary.type_name()));
  std::ostringstream html;
  const std::string title = htmlEscape(report.title);
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>" << title << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
       << "<h1>" << title << "</h1>\n";
  if (report.summary.contains("status")) writeVerdictCard(html, verdictOf(report.summary));
  writeKeyFigures(html, keyFiguresOf(report.summary), jointFiguresOf(report.summary));
  // The sections with files are written first: a file that cannot be embedded adds a note, and the
  // notes come before them on the page.
  std::vector<std::string> notes = report.notes;
  std::ostringstream body;
  if (report.replay) writeReplaySection(body, report.replay->scene, report.replay->threeJs);
  for (const ReportTable& t : report.tables) writeTable(body, t);
  writeGallery(body, "Plots", report.plots, runFolder, notes);
  writeGallery(body, "Snapshots", report.snapshots, runFolder, notes);
  writeGallery(body, "Snapshots at events", report.eventSnapshots, runFolder, notes);
  if (report.film) writeFilmSection(body, *report.film, runFolder, notes);
  if (!notes.empty()) {
    html << "<section class=\"notes\">\n<h2>Notes</h2>\n<ul>\n";
    for (const std::string& note : notes) html << "<li>" << htmlEscape(note) << "</li>\n";
    html << "</ul>\n</section>\n";
  }
  html << body.str();
  std::vector<std::pair<std::string, std::string>> rows;
  flatten(report.summary, "", rows);
  if (!report.summary.empty()) {  // every value, folded away below what a reader looks at first
    html << "<details class=\"summary\">\n<summary>Summary (summary.json, every value)</summary>\n<table>\n";
    for (const auto& [key, value] : rows)
      html << "<tr><th>" << htmlEscape(key) << "</th><td>" << htmlEscape(value) << "</td></tr>\n";
    html << "</table>\n</details>\n";
  }
  html << "</body>\n</html>\n";
  return html.str();
}

std::string writeHtmlReport(const HtmlReport& report, const std::string& runFolder) {
  const std::string page = renderHtml(report, runFolder);
  const std::string path = (std::filesystem::path(runFolder) / "report.html").string();
  writeFileAtomically(path, page);
  return path;
}

}  // namespace ridersim::report
