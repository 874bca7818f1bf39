#pragma once
// Where ridersim finds its shipped data (bodies/, motions/, scenarios/).

#include <string>

namespace ridersim {

/// The data folder: $RIDERSIM_DATA_DIR if set, else the source tree the program was built from.
std::string dataDirectory();

/// `relative` inside the data folder, e.g. dataPath("bodies/vehicle.yaml").
std::string dataPath(const std::string& relative);

/// `path` as named inside `file`: relative paths are relative to the folder of `file`; an empty or
/// absolute path is returned as it is.
std::string resolveBeside(const std::string& file, const std::string& path);

/// Why `name` cannot be the name of a folder inside out/ (the default output folder of a run or a study
/// is out/<name>), or empty if it can: a name is one path component, never a path. Refused: empty,
/// "." and "..", a slash or backslash, a control character, a leading '.' (hidden, or a way up) or
/// '-' (read as an option by other tools), more than 100 bytes.
std::string folderNameProblem(const std::string& name);

}  // namespace ridersim
