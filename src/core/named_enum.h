#pragma once
// One name table per enumeration: the spelling of each value in files, messages and outputs.
//
// A kind that is written somewhere (a scenario key, a column of events.csv, a string of summary.json)
// gets exactly one table, next to its enum, by specialising EnumNames:
//
//   template <> struct EnumNames<GearConstraint> {
//     static constexpr std::array<std::pair<GearConstraint, std::string_view>, 2> table{{
//         {GearConstraint::SpeedCoupler, "speed"}, {GearConstraint::ReducedInertia, "reduced"}}};
//   };
//
// nameOf(), parseName() and namesOf() then give the three uses: writing a value, reading one back,
// and listing the accepted spellings (a loader's choices, in table order, and its error messages).
// A string compared with a literal elsewhere is a second table that can drift from the first.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ridersim {

/// Specialise with `static constexpr std::array<std::pair<E, std::string_view>, N> table`: each name
/// once, every value that is written or read somewhere once (a value only code uses may have none).
template <class E>
struct EnumNames;

/// The name of `value` ("?" for a value outside the table, e.g. one cast from a bad integer).
template <class E>
constexpr std::string_view nameOf(E value) {
  for (const auto& [v, name] : EnumNames<E>::table)
    if (v == value) return name;
  return "?";
}

/// The value called `name`, or nothing if no value has that name.
template <class E>
constexpr std::optional<E> parseName(std::string_view name) {
  for (const auto& [v, n] : EnumNames<E>::table)
    if (n == name) return v;
  return std::nullopt;
}

/// Every name, in table order.
template <class E>
std::vector<std::string> namesOf() {
  std::vector<std::string> out;
  for (const auto& entry : EnumNames<E>::table) out.emplace_back(entry.second);
  return out;
}

/// Names as a message lists them: joinNames({"a", "b", "c"}) is "'a', 'b' or 'c'"; `last` joins the
/// final two (", " to list them all), `quote` encloses each.
inline std::string joinNames(const std::vector<std::string>& names, std::string_view last = " or ",
                             std::string_view quote = "'") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : std::string_view(", ");
    out.append(quote).append(names[i]).append(quote);
  }
  return out;
}

}  // namespace ridersim
