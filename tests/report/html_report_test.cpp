// report.html: written whole, self-contained, with relative links to the given images and every text
// HTML-escaped.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/diagnostics.h"
#include "report/html_report.h"
#include "../support/temp_folder.h"

namespace ridersim::report {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

HtmlReport sampleReport() {
  HtmlReport report;
  report.title = "Scenario D <panic> & brake";
  report.summary = {{"scenario", "D"},
                    {"duration_s", 15.0},
                    {"safety", {{"tripped", true}, {"trip_time_s", 12.0345678}}},
                    {"gains", {-6423, -709, -2215, -409}},
                    {"note", "force > 150 N"}};
  report.plots = {{"plots/speed.png", "Speed & set-point (Fig. 9)"}, {"plots/platform force.png", "Platform force"}};
  report.snapshots = {{"snapshots/side-t12.00.png", "side view at 12.00 s"}};
  report.notes = {"plots skipped: \"gnuplot\" not found"};
  return report;
}

TEST(HtmlReport, WritesReportHtmlLinkingTheImagesRelatively) {
  test::TempFolder folder;
  const std::string path = writeHtmlReport(sampleReport(), folder.path().string());
  EXPECT_EQ(path, folder / "report.html");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"report.html"});
  const std::string html = readFile(path);
  EXPECT_TRUE(contains(html, "<img src=\"plots/speed.png\"")) << html;
  EXPECT_TRUE(contains(html, "<a href=\"plots/speed.png\">"));
  EXPECT_TRUE(contains(html, "<img src=\"plots/platform%20force.png\""));
  EXPECT_TRUE(contains(html, "<img src=\"snapshots/side-t12.00.png\""));
  EXPECT_TRUE(contains(html, "<figcaption>side view at 12.00 s</figcaption>"));
}

TEST(HtmlReport, EscapesEveryText) {
  const std::string html = renderHtml(sampleReport(), ".");
  EXPECT_TRUE(contains(html, "<title>Scenario D &lt;panic&gt; &amp; brake</title>"));
  EXPECT_TRUE(contains(html, "<h1>Scenario D &lt;panic&gt; &amp; brake</h1>"));
  EXPECT_TRUE(contains(html, "alt=\"Speed &amp; set-point (Fig. 9)\""));
  EXPECT_TRUE(contains(html, "<td>force &gt; 150 N</td>"));
  EXPECT_TRUE(contains(html, "<li>plots skipped: &quot;gnuplot&quot; not found</li>"));
  EXPECT_FALSE(contains(html, "<panic>"));
  EXPECT_EQ(htmlEscape("a'b\"c<d>&e"), "a&#39;b&quot;c&lt;d&gt;&amp;e");
}

TEST(HtmlReport, SummaryTableFlattensObjectsAndListsArrays) {
  const std::string html = renderHtml(sampleReport(), ".");
  EXPECT_TRUE(contains(html, "<tr><th>safety.tripped</th><td>true</td></tr>")) << html;
  EXPECT_TRUE(contains(html, "<tr><th>safety.trip_time_s</th><td>12.0346</td></tr>"));
  EXPECT_TRUE(contains(html, "<tr><th>gains</th><td>-6423, -709, -2215, -409</td></tr>"));
  EXPECT_TRUE(contains(html, "<tr><th>scenario</th><td>D</td></tr>"));
  EXPECT_TRUE(contains(html, "<tr><th>duration_s</th><td>15</td></tr>"));
}

// The run's verdict is the first thing on the page, before the plots; the full summary comes last,
// folded away; a fall marks the card as an alert.
TEST(HtmlReport, TheVerdictComesFirstAndTheFullSummaryIsFoldedAwayLast) {
  HtmlReport report = sampleReport();
  report.summary["status"] = "fell";
  report.summary["end_time_s"] = 4.658;
  report.summary["message"] = "chassis pitch 45.2° is beyond the 45° fall limit";
  report.plots = {{"plots/pitch.png", "pitch"}};
  const std::string html = renderHtml(report, ".");
  const std::size_t card = html.find("<section class=\"verdict alert\" id=\"verdict\">");
  ASSERT_NE(card, std::string::npos) << html;
  EXPECT_NE(html.find("<tr><th>fell</th><td>YES at 4.658 s: chassis pitch 45.2° is beyond the 45° fall limit</td></tr>", card),
            std::string::npos);
  const std::size_t plots = html.find("<h2>Plots</h2>"), details = html.find("<details class=\"summary\">");
  EXPECT_LT(card, plots);
  EXPECT_LT(plots, details);
  EXPECT_EQ(html.find("<h2>Summary</h2>"), std::string::npos);
}

TEST(HtmlReport, IsSelfContained) {
  const std::string html = renderHtml(sampleReport(), ".");
  EXPECT_TRUE(contains(html, "<style>"));
  for (const char* external : {"<link", "<script", "http://", "https://", "@import", "url("})
    EXPECT_FALSE(contains(html, external)) << external;
}

TEST(HtmlReport, AbsoluteImagePathsInsideTheRunFolderBecomeRelative) {
  test::TempFolder folder;
  HtmlReport report;
  report.title = "t";
  report.snapshots = {{folder / "snapshots/front-t1.00.png", "front"}};
  EXPECT_TRUE(contains(renderHtml(report, folder.path().string()), "src=\"snapshots/front-t1.00.png\""));
}

TEST(HtmlReport, EmptySectionsAreLeftOut) {
  HtmlReport report;
  report.title = "only a title";
  const std::string html = renderHtml(report, ".");
  for (const char* section : {"Summary", "Plots", "Snapshots", "Notes"}) EXPECT_FALSE(contains(html, section)) << section;
}

TEST(HtmlReport, ABadSummaryIsAnInputErrorAndAMissingFolderAnIoError) {
  HtmlReport report = sampleReport();
  report.summary = nlohmann::json::array({1, 2});
  EXPECT_THROW(renderHtml(report, "."), InputError);
  test::TempFolder folder;
  EXPECT_THROW(writeHtmlReport(sampleReport(), folder / "missing"), IoError);
  EXPECT_TRUE(folder.entries().empty());
}

// The film plays in the page with the browser's player, linked relatively; without one, no player.
TEST(HtmlReport, ShowsTheFilmInAVideoElementOnlyWhenThereIsOne) {
  HtmlReport report = sampleReport();
  EXPECT_FALSE(contains(renderHtml(report, "."), "<video"));
  report.film = ReportFilm{"run.mp4", "follow view, 11 frames at 25 fps <0.44 s>", 640, 360};
  const std::string html = renderHtml(report, ".");
  EXPECT_TRUE(contains(html, "<video controls preload=\"metadata\" src=\"run.mp4\" width=\"640\" height=\"360\">"))
      << html;
  EXPECT_TRUE(contains(html, "<figcaption>follow view, 11 frames at 25 fps &lt;0.44 s&gt;</figcaption>"));
  EXPECT_TRUE(contains(html, "<h2>Film</h2>"));
}

}  // namespace
}  // namespace ridersim::report
