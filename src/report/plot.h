#pragma once
// Line plots of CSV time series as PNG, drawn by gnuplot (Debian: gnuplot-nox).
//
//   PlotSpec spec;
//   spec.title = "Speed and set-point";
//   spec.xColumn = "time_s";           spec.xLabel = "time [s]";
//   spec.yLabel = "speed [m/s]";
//   spec.series = {{"setpoint_m_s", "set-point"}, {"speed_m_s", "vehicle speed"}};
//   spec.verticalMarkers = {{12.03, "safety trip"}};
//   PlotResult r = Plotter().plot(spec, "run/timeseries.csv", "run/plots/speed.png");
//   if (!r.written()) std::cerr << r.message << '\n';   // no gnuplot: the run goes on
//
// A plot is a presentation of data already written, so a missing or failing gnuplot is reported
// through PlotResult and never thrown. A spec that does not match the CSV (a misspelt column) is a
// caller's mistake and throws InputError.

#include <string>
#include <vector>

#include "report/csv_header.h"

namespace ridersim::report {

/// Which y axis a curve or line is measured on.
enum class Axis { Left, Right };

/// One curve: a CSV column against the x column.
struct PlotSeries {
  std::string column;      ///< name in the CSV header row
  std::string label;       ///< legend text; the column name when empty
  Axis axis = Axis::Left;
  std::string color;       ///< "#rrggbb"; empty picks the next colour of the palette
  bool points = false;     ///< dots (a scatter of independent runs) instead of a line through the rows
  /// Only the rows whose `whereColumn` holds `whereValue` (e.g. the runs of one outcome); empty: all.
  std::string whereColumn;
  double whereValue = 0;
};

/// A horizontal reference line, e.g. a threshold.
struct HorizontalLine {
  double value = 0;        ///< in the units of its axis
  std::string label;       ///< legend text, e.g. "threshold 150 N"
  Axis axis = Axis::Left;
};

/// A vertical marker at an x value, e.g. the time of an event.
struct VerticalMarker {
  double x = 0;            ///< in the units of the x column
  std::string label;       ///< written beside the top of the marker
};

/// What to plot and how it is labelled. Units belong in the labels ("time [s]").
struct PlotSpec {
  std::string title;
  std::string xColumn;     ///< CSV column for the x axis
  std::string xLabel;
  std::string yLabel;      ///< left axis
  std::string y2Label;     ///< right axis, shown when a series or line uses it
  std::vector<PlotSeries> series;
  std::vector<HorizontalLine> horizontalLines;
  std::vector<VerticalMarker> verticalMarkers;
  int width = 1000;        ///< [pixels]
  int height = 600;        ///< [pixels]
};

/// Outcome of a plot that did not throw.
struct PlotResult {
  enum class Status {
    Written,      ///< the PNG is at the requested path
    ToolMissing,  ///< gnuplot could not be started (not installed, or not at the configured name)
    ToolFailed,   ///< gnuplot ran but produced no valid PNG
  };
  Status status = Status::Written;
  std::string message;  ///< empty when written; otherwise what happened and what to do, for the user

  bool written() const { return status == Status::Written; }
};

/// Smallest and largest accepted plot width and height [pixels].
constexpr int kMinPlotSize = 100;
constexpr int kMaxPlotSize = 8192;

/// Throws InputError (key "plot") listing every problem of `spec` against `header`: no series, unknown
/// columns (with the closest column name), a size outside [kMinPlotSize, kMaxPlotSize], a malformed
/// colour, or a CSV without data rows.
void validatePlotSpec(const PlotSpec& spec, const CsvHeader& header, const std::string& csvPath);

/// The gnuplot script that draws `spec` from `csvPath` into `pngPath` (pngcairo if this gnuplot has it,
/// else png). `header` maps column names to numbers; the spec must be valid for it.
std::string gnuplotScript(const PlotSpec& spec, const CsvHeader& header, const std::string& csvPath,
                          const std::string& pngPath);

/// Runs gnuplot as a subprocess.
class Plotter {
 public:
  /// `executable`: a name looked up on PATH, or a path.
  explicit Plotter(std::string executable = "gnuplot");

  /// Draws `spec` from `csvPath` into `pngPath`, replacing it only when the new PNG is complete.
  /// Throws InputError for a spec that does not fit the CSV (validatePlotSpec) or a CSV that cannot be
  /// read, IoError for an output folder that cannot be written; reports gnuplot trouble in the result.
  PlotResult plot(const PlotSpec& spec, const std::string& csvPath, const std::string& pngPath) const;

  const std::string& executable() const { return executable_; }

 private:
  std::string executable_;
};

}  // namespace ridersim::report
