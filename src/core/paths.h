#pragma once
// Where ridersim finds its shipped data (bodies/, motions/, scenarios/).

#include <string>

namespace ridersim {

/// The data folder: $RIDERSIM_DATA_DIR if set, else the source tree the program was built from.
std::string dataDirectory();

/// `relative` inside the data folder, e.g. dataPath("bodies/vehicle.yaml").
std::string dataPath(const std::string& relative);

/// `path` as named inside `file`: a relative path is relative to the folder of `file`. When nothing is
/// there, the path less its leading "../" and "./" steps is looked for in the data folder
/// (dataDirectory()): inside the shipped data folder it names (bodies/, motions/, scenarios/), else
/// inside scenarios/. So a shipped scenario copied anywhere keeps finding `../bodies/vehicle.yaml`, and a
/// shipped study copied anywhere its base scenario `../D-panic-crouch-safety.yaml`. An empty or absolute
/// path is returned as it is; a path found in neither place is returned beside `file`, where its error
/// names it.
std::string resolveBeside(const std::string& file, const std::string& path);

/// The shipped data folders that resolveBeside() falls back to.
inline constexpr const char* kShippedDataFolders[] = {"bodies", "motions", "scenarios"};

/// Why `name` cannot be the name of a folder inside out/ (the default output folder of a run or a study
/// is out/<name>), or empty if it can: a name is one path component, never a path. Refused: empty,
/// "." and "..", a slash or backslash, a control character, a leading '.' (hidden, or a way up) or
/// '-' (read as an option by other tools), more than 100 bytes.
std::string folderNameProblem(const std::string& name);

}  // namespace ridersim
