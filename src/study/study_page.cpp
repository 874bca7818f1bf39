#include "study/study_page.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "report/base64.h"
#include "report/output_file.h"
#include "study/study_plots.h"
#include "study/sweep_table.h"

namespace ridersim::study {

namespace {

using report::htmlEscape;

// Inline: the page must stand alone.
constexpr const char* kStudyStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 2rem auto;
       max-width: 1400px; padding: 0 1rem; color: #222; background: #fafafa; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.2rem; border-bottom: 1px solid #ddd; padding-bottom: 0.3rem; margin-top: 2rem; }
.counts { font-size: 1.3rem; background: #fff; border: 1px solid #ccc; border-left: 6px solid #33a02c;
          border-radius: 4px; padding: 0.6rem 1rem; }
.counts.alert { border-left-color: #e31a1c; }
.counts .n { font-weight: 700; }
.counts .zero { color: #777; }
.facts { color: #555; }
.notes li { color: #8a4b00; }
.scroll { overflow-x: auto; max-height: 36rem; overflow-y: auto; border: 1px solid #e3e3e3; background: #fff; }
table { border-collapse: collapse; font-size: 0.88rem; }
th, td { text-align: left; padding: 0.2rem 0.7rem 0.2rem 0.3rem; border-bottom: 1px solid #eee; white-space: nowrap; }
#runs th { position: sticky; top: 0; background: #f0f0f0; cursor: pointer; user-select: none; }
#runs th[aria-sort=ascending]::after { content: " \25B2"; }
#runs th[aria-sort=descending]::after { content: " \25BC"; }
#runs td.num { text-align: right; font-family: ui-monospace, "DejaVu Sans Mono", monospace; }
#runs td.cmd code { font-size: 0.8rem; user-select: all; color: #333; }
.outcome { font-weight: 600; }
.o-triggered { color: #1b7a1b; } .o-missed, .o-not_triggered { color: #c35a00; } .o-false_alarm { color: #6a3d9a; }
.o-fell { color: #c0161a; } .o-failed, .o-bad_input { color: #555; } .o-complete { color: #1f5f9a; }
.gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 1.2rem; }
figure { margin: 0; background: #fff; border: 1px solid #e3e3e3; border-radius: 4px; padding: 0.5rem; }
figure img { width: 100%; height: auto; display: block; }
figcaption { font-size: 0.88rem; color: #555; margin-top: 0.4rem; }
details > summary { cursor: pointer; font-size: 1.2rem; margin-top: 2rem; }
pre { background: #fff; border: 1px solid #e3e3e3; padding: 0.6rem; overflow-x: auto; }
)";

// Sorts #runs by the clicked column: by number when every cell of it is one, else as text.
constexpr const char* kSortScript = R"(
document.querySelectorAll('#runs th').forEach(function (th, column) {
  th.addEventListener('click', function () {
    var body = document.querySelector('#runs tbody');
    var rows = Array.prototype.slice.call(body.rows);
    var ascending = th.getAttribute('aria-sort') !== 'ascending';
    document.querySelectorAll('#runs th').forEach(function (h) { h.removeAttribute('aria-sort'); });
    th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
    var key = function (row) { var c = row.cells[column]; return c.hasAttribute('data-v') ? c.getAttribute('data-v') : c.textContent; };
    var numeric = rows.every(function (r) { var k = key(r); return k === '' || !isNaN(Number(k)); });
    rows.sort(function (a, b) {
      var x = key(a), y = key(b);
      if (numeric) {
        if (x === '' || y === '') return x === y ? 0 : (x === '' ? 1 : -1);  // empty cells last
        return ascending ? Number(x) - Number(y) : Number(y) - Number(x);
      }
      return ascending ? x.localeCompare(y) : y.localeCompare(x);
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
)";

/// The image as a data: URI, or its relative path when it cannot be read (`missing` says so).
std::string imageSource(const std::string& folder, const std::string& path, bool& missing) {
  std::ifstream in(folder + "/" + path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in || bytes.str().empty()) {
    missing = true;
    return path;
  }
  return report::dataUri("image/png", bytes.str());
}

std::string gallery(const std::string& id, const std::vector<report::ReportImage>& images, const std::string& folder,
                    std::vector<std::string>& unread) {
  std::string html = fmt::format("<div class=\"gallery\" id=\"{}\">\n", id);
  for (const report::ReportImage& image : images) {
    bool missing = false;
    const std::string source = imageSource(folder, image.path, missing);
    if (missing) unread.push_back(image.path);
    html += fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n", htmlEscape(source),
                        htmlEscape(image.caption), htmlEscape(image.caption));
  }
  return html + "</div>\n";
}

std::string countsBlock(const StudyPage& page) {
  int runs = 0, bad = 0;
  std::string parts;
  for (const auto& [outcome, n] : page.counts) {
    runs += n;
    const bool alert = outcome == RunOutcome::Missed || outcome == RunOutcome::FalseAlarm || outcome == RunOutcome::Fell ||
                       outcome == RunOutcome::Failed || outcome == RunOutcome::BadInput;
    if (alert) bad += n;
    if (n == 0 && outcome != RunOutcome::Fell && outcome != RunOutcome::Failed) continue;
    parts += fmt::format("{}<span id=\"count-{}\" class=\"o-{}{}\"><span class=\"n\">{}</span> {}</span>",
                         parts.empty() ? "" : ", ", nameOf(outcome), nameOf(outcome), n == 0 ? " zero" : "", n,
                         outcomeWords(outcome));
  }
  return fmt::format("<p id=\"outcome-counts\" class=\"counts{}\" data-runs=\"{}\">{} runs: {}</p>\n", bad > 0 ? " alert" : "",
                     runs, runs, parts);
}

/// A cell: a number to 3 significant figures, sorted by its full value; text as it is.
std::string cell(const std::string& text) {
  double value = 0;
  if (numberIn(text, value))
    return fmt::format("<td class=\"num\" data-v=\"{}\">{:.3g}</td>", htmlEscape(text), value);
  return fmt::format("<td>{}</td>", htmlEscape(text));
}

std::string runsTable(const RunsTable& t) {
  std::string html = "<div class=\"scroll\"><table id=\"runs\"><thead><tr>";
  for (const std::string& column : t.header)
    html += fmt::format("<th title=\"{}\">{}</th>", htmlEscape(column), htmlEscape(column == "run" || column == "outcome"
                                                                                      ? column : axisLabel(column)));
  html += "<th>reproduce this run</th></tr></thead>\n<tbody>\n";
  const int outcomeColumn = columnOf(t.header, "outcome");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    html += fmt::format("<tr id=\"{}\" data-outcome=\"{}\" data-command=\"{}\">", htmlEscape(t.ids[r]),
                        nameOf(t.outcomes[r]), htmlEscape(t.commands[r]));
    for (std::size_t c = 0; c < t.rows[r].size(); ++c)
      html += static_cast<int>(c) == outcomeColumn
                  ? fmt::format("<td class=\"outcome o-{}\">{}</td>", nameOf(t.outcomes[r]), htmlEscape(outcomeWords(t.outcomes[r])))
                  : cell(t.rows[r][c]);
    html += fmt::format("<td class=\"cmd\"><code>{}</code></td></tr>\n", htmlEscape(t.commands[r]));
  }
  return html + "</tbody></table></div>\n";
}

std::string textTable(const report::ReportTable& t) {
  std::string html = fmt::format("<h2>{}</h2>\n<div class=\"scroll\"><table><thead><tr>", htmlEscape(t.title));
  for (const std::string& h : t.header) html += "<th>" + htmlEscape(h) + "</th>";
  html += "</tr></thead><tbody>\n";
  for (const std::vector<std::string>& row : t.rows) {
    html += "<tr>";
    for (const std::string& c : row) html += "<td>" + htmlEscape(c) + "</td>";
    html += "</tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

}  // namespace

std::string renderStudyPage(const StudyPage& page, const std::string& folder) {
  std::vector<std::string> unread;
  std::string body;
  if (!page.runs.rows.empty())
    body += "<h2>Runs</h2>\n<p class=\"facts\">Click a column's name to sort by it. Each row's command makes that run "
            "alone, with its full report.</p>\n" + runsTable(page.runs);
  if (!page.plots.empty()) body += "<h2>Plots</h2>\n" + gallery("plots", page.plots, folder, unread);
  if (!page.detectorCurves.empty())
    body += "<h2>Detector curves</h2>\n" + gallery("detector-curves", page.detectorCurves, folder, unread);
  for (const report::ReportTable& t : page.tables) body += textTable(t);
  body += "<details><summary>The study's totals (sweep.json)</summary>\n<pre>" + htmlEscape(page.totals.dump(2)) +
          "</pre></details>\n";
  std::vector<std::string> notes = page.notes;
  for (const std::string& path : unread) notes.push_back(path + " could not be read: linked, not embedded");
  std::string head = fmt::format("<h1>Study {}</h1>\n", htmlEscape(page.name));
  if (!page.description.empty()) head += "<p>" + htmlEscape(page.description) + "</p>\n";
  head += countsBlock(page);
  for (const std::string& fact : page.facts) head += "<p class=\"facts\">" + htmlEscape(fact) + "</p>\n";
  if (!notes.empty()) {
    head += "<ul class=\"notes\">\n";
    for (const std::string& n : notes) head += "<li>" + htmlEscape(n) + "</li>\n";
    head += "</ul>\n";
  }
  return fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>ridersim study: {}</title>\n"
                     "<style>{}</style>\n</head>\n<body>\n{}{}<script>{}</script>\n</body>\n</html>\n",
                     htmlEscape(page.name), kStudyStyle, head, body, kSortScript);
}

std::string writeStudyPage(const StudyPage& page, const std::string& folder) {
  const std::string path = folder + "/report.html";
  report::writeFileAtomically(path, renderStudyPage(page, folder));
  return path;
}

}  // namespace ridersim::study
