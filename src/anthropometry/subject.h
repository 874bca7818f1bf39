#pragma once
// The person to scale the driver model to.

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "core/named_enum.h"

namespace ridersim::anthropometry {

enum class Sex { Male, Female };

/// The value named `text`; throws InputError naming `key` otherwise.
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

namespace ridersim {

/// The sexes' spelling in scenarios, tables, population models, studies and outputs.
template <>
struct EnumNames<anthropometry::Sex> {
  static constexpr std::array<std::pair<anthropometry::Sex, std::string_view>, 2> table{
      {{anthropometry::Sex::Male, "male"}, {anthropometry::Sex::Female, "female"}}};
};

}  // namespace ridersim

namespace ridersim::anthropometry {

/// nameOf(sex) as the std::string that labels and messages are built from.
inline std::string sexName(Sex sex) { return std::string(nameOf(sex)); }

}  // namespace ridersim::anthropometry
