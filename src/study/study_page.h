#pragma once
// A study's report.html: one page that stands alone (style, script and images inside it, the images
// as data: URIs), so that it survives being mailed. Top to bottom: the study and its outcome counts,
// how it ran, the notes, the runs table (sortable by any column, each row with the command that
// makes that run alone), the plots, the detector curves, the pass/fail table, the study's totals
// folded away.
//
// For a test or a browser to find: the counts are `#outcome-counts`, each `#count-<outcome>`
// (e.g. #count-missed) holding its number; the runs table is `#runs`, a row per run with the run's id
// as its id and its command in `data-command`; the plots are `#plots img`, the detector curves
// `#detector-curves img`.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/html_report.h"
#include "study/run_outcome.h"

namespace ridersim::study {

/// The runs table: text cells, a header first; numbers are shown to 3 significant figures and
/// sorted by their full value.
struct RunsTable {
  std::vector<std::string> header;       ///< column names (sweep.csv's), shown with their units
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> ids;          ///< per row, the run's id
  std::vector<RunOutcome> outcomes;      ///< per row
  std::vector<std::string> commands;     ///< per row, the command that reproduces the run
};

struct StudyPage {
  std::string name, description;
  std::vector<std::pair<RunOutcome, int>> counts;
  std::vector<std::string> facts;        ///< how it ran, one line each
  std::vector<std::string> notes;        ///< remarks (gnuplot missing …)
  RunsTable runs;
  std::vector<report::ReportImage> plots, detectorCurves;  ///< paths relative to the study folder
  std::vector<report::ReportTable> tables;
  nlohmann::json totals;                 ///< sweep.json's content
};

/// The page; the images are read from `folder` and embedded (one that cannot be read is linked, and
/// a note says so).
std::string renderStudyPage(const StudyPage& page, const std::string& folder);

/// Writes `folder`/report.html (replacing it only when complete) and returns its path.
std::string writeStudyPage(const StudyPage& page, const std::string& folder);

}  // namespace ridersim::study
