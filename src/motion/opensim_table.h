#pragma once
// An OpenSim table of joint angles: a .mot or .sto file (Storage format, version 1) as OpenSim's
// Inverse Kinematics, its GUI and ridersim's own joint_angles.mot write it.
//
//   Coordinates                     <- optional name line
//   version=1
//   nRows=3                         <- checked against the rows when given
//   nColumns=4                      <- checked against the labels when given (time included)
//   inDegrees=yes                   <- required: yes (degrees) or no (radians)
//   (free text lines)
//   endheader
//   time    hip_flexion_r   knee_angle_r   ...   <- labels, "time" first
//   0.00    12.5            30.1           ...   <- rows, tab- or space-separated
//
// Labels written as OpenSim 4's state paths (`/jointset/knee_r/knee_angle_r/value`) are read as the
// coordinate's name (`knee_angle_r`); a `.../speed` column keeps its path and drives nothing.
// Every problem is an InputError naming the file, the line and the column (1-based characters).

#include <string>
#include <vector>

namespace ridersim::motion {

struct OpenSimTable {
  std::string file;             ///< as the user named it
  std::string name;             ///< the header's name line, empty if none
  bool inDegrees = true;
  int labelLine = 0;            ///< the line of the labels
  /// Column labels after "time", with their character columns on the label line.
  std::vector<std::string> labels;
  std::vector<int> labelColumns;
  std::vector<double> times;                 ///< [s], increasing
  std::vector<int> rowLines;                 ///< the line of each row
  std::vector<std::vector<double>> values;   ///< values[column][row], as written (deg or rad)
  std::vector<std::vector<int>> valueColumns;  ///< character column of each value, like values

  /// Index in `labels` of a column, or -1.
  int find(const std::string& label) const;
};

/// Reads `file` (a regular file of at most 64 MiB). Throws InputError.
OpenSimTable readOpenSimTable(const std::string& file);
/// The same from text; `file` names it in messages.
OpenSimTable parseOpenSimTable(const std::string& text, const std::string& file);

/// True for a file name ending in .mot or .sto (any case).
bool isOpenSimTableFile(const std::string& file);

}  // namespace ridersim::motion
