#pragma once
// The person to scale the driver model to.

#include <string>

namespace ridersim::anthropometry {

enum class Sex { Male, Female };

std::string sexName(Sex sex);  ///< "male" or "female"
/// "male" or "female"; throws InputError naming `key` otherwise.
Sex parseSex(const std::string& text, const std::string& key);

struct Subject {
  double height = 0;        ///< stature [m]
  double mass = 0;          ///< body mass [kg]
  Sex sex = Sex::Male;
  /// A table name ("winter", "zatsiorsky", "deleva", "paper": bodies/anthropometry/<name>.yaml or,
  /// for "paper", bodies/driver-paper.yaml) or the path of a table file.
  std::string table = "winter";
};

}  // namespace ridersim::anthropometry
