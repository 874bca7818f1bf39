#pragma once
// The key figures of a run, shown in report.html right after the verdict card: the peaks a reader
// compares between runs (chassis pitch, motor torque, platform force, joint loads, braking and stop),
// each to three significant figures with its unit, taken from the run's summary (summary.json) alone.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ridersim::report {

struct KeyFigure {
  std::string label;  ///< what it is, e.g. "peak chassis pitch"
  std::string value;  ///< three significant figures, e.g. "12.1"
  std::string unit;   ///< e.g. "°", "N·m"; empty for a ratio
};

/// The peak loads of one joint (the larger of its left and right sides).
struct JointFigure {
  std::string joint;   ///< e.g. "knee"
  std::string force;   ///< [N], three significant figures
  std::string moment;  ///< [N·m], three significant figures
};

/// The key figures of the run whose summary is `summary`, in reading order; a figure the run did not
/// record (no safety section, the stop when the detector did not fire) is left out.
std::vector<KeyFigure> keyFiguresOf(const nlohmann::json& summary);

/// The peak loads of the main joints (ankle, knee, hip, shoulder, elbow, neck) the run recorded;
/// none for a rigid driver.
std::vector<JointFigure> jointFiguresOf(const nlohmann::json& summary);

/// `value` to three significant figures in plain decimals (12.1, 249, 1840, 0.0523), without an
/// exponent from 0.001 to 10^7; outside that range, in exponent form (3.18e-12); NaN and infinities
/// as "nan", "inf", "-inf".
std::string threeFigures(double value);

}  // namespace ridersim::report
