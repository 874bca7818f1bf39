#pragma once
// The person to scale the driver model to.

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/fields.h"
#include "core/named_enum.h"

namespace ridersim::anthropometry {

enum class Sex { Male, Female };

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

/// Limits beyond which a subject is not a human adult or child at all: an InputError, whatever the
/// table. (Narrower, table-specific ranges give warnings.)
struct SubjectLimits {
  static constexpr double kMinHeight = 0.5, kMaxHeight = 2.5;  ///< [m]
  static constexpr double kMinMass = 10, kMaxMass = 300;       ///< [kg]
  static constexpr double kMinBmi = 10, kMaxBmi = 80;          ///< [kg/m²]
};

/// The names of the shipped segment tables ("winter", "zatsiorsky", "deleva", "paper").
const std::vector<std::string>& knownTables();

/// "male" or "female"; throws InputError naming `key` otherwise.
Sex parseSex(const std::string& text, const std::string& key);

struct Subject {
  double height = 0;        ///< stature [m]
  double mass = 0;          ///< body mass [kg]
  Sex sex = Sex::Male;
  /// A table name ("winter", "zatsiorsky", "deleva", "paper": bodies/anthropometry/<name>.yaml or,
  /// for "paper", bodies/driver-paper.yaml) or the path of a table file.
  std::string table = "winter";

  /// A scenario's `subject` section. Height and mass each in range can still make no human (BMI):
  /// checkSubject (scaling.h) judges the pair after the read.
  template <class V>
  void fields(V& v) {
    using fields::Info;
    using L = SubjectLimits;
    v.number(Info{"height_m", "stature"}.in("m").within(yaml::Range::closed(L::kMinHeight, L::kMaxHeight)).mustGive(),
             height);
    v.number(Info{"mass_kg", "body mass"}.in("kg").within(yaml::Range::closed(L::kMinMass, L::kMaxMass)).mustGive(),
             mass);
    v.choice(Info{"sex", "which of the table's variants scales the segments"}, sex);
    v.text(Info{"table", "the segment table the driver is scaled with (bodies/anthropometry/)"}
               .among(knownTables()),
           table);
  }
};

/// nameOf(sex) as the std::string that labels and messages are built from.
inline std::string sexName(Sex sex) { return std::string(nameOf(sex)); }

}  // namespace ridersim::anthropometry
