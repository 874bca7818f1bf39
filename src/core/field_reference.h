#pragma once
// The reference of declared fields (core/fields.h): one row per key, with its unit, range, default
// and meaning, from the same declarations that read and write the values. `ridersim keys` prints it
// and the scenarios' key reference page is generated from it.

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/fields.h"
#include "core/named_enum.h"

namespace ridersim::fields {

/// One key of the reference.
struct KeyRow {
  std::string key;           ///< dotted path, e.g. "safety.tilt_back.max_tilt_deg"
  std::string kind;          ///< "number", "whole number", "true/false", "text", "file", "one of: a, b", ...
  std::string unit;          ///< file unit; empty: none
  std::string range;         ///< what a file value must be (empty: anything of its kind)
  std::string defaultValue;  ///< in file units; "required" when a file must give it; "none" when empty
  std::string meaning;
};

template <class S>
void listKeys(const S& s, const std::string& prefix, std::vector<KeyRow>& rows);

/// Whether a custom value lists keys of its own beneath its row: a list of sections
/// (core/field_one_of.h) provides `listFieldKeys(const T&, prefix, rows)` beside its type.
template <class T, class = void>
struct ListsFieldKeys : std::false_type {};
template <class T>
struct ListsFieldKeys<T, std::void_t<decltype(listFieldKeys(std::declval<const T&>(), std::declval<const std::string&>(),
                                                            std::declval<std::vector<KeyRow>&>()))>>
    : std::true_type {};

/// Appends a row per declared field (and per field of every nested section) to `rows`.
class ReferenceLister {
 public:
  ReferenceLister(std::string prefix, std::vector<KeyRow>& rows) : prefix_(std::move(prefix)), rows_(rows) {}

  void number(const Info& i, const double& v) const { add(i, "number", i.range.describe(), format(i.fileValue(v))); }
  void optionalNumber(const Info& i, const std::optional<double>& v) const {
    add(i, "number", i.range.describe(), v ? format(i.fileValue(*v)) : "none");
  }
  template <class Int>
  void integer(const Info& i, const Int& v) const { add(i, "whole number", i.range.describe(), fmt::format("{}", v)); }
  template <class Int>
  void optionalInteger(const Info& i, const std::optional<Int>& v) const {
    add(i, "whole number", i.range.describe(), v ? fmt::format("{}", *v) : "none");
  }
  void numbers(const Info& i, const std::vector<double>& v) const {
    std::string d;
    for (double x : v) d += (d.empty() ? "" : ", ") + format(i.fileValue(x));
    add(i, "list of numbers", i.range.describe(), "[" + d + "]");
  }
  void flag(const Info& i, const bool& v) const { add(i, "true/false", "", v ? "true" : "false"); }
  void text(const Info& i, const std::string& v) const {
    add(i, i.names.empty() ? "text" : "one of: " + join(i.names), "", v.empty() ? "none" : v);
  }
  void path(const Info& i, const std::string& v) const { add(i, "file", "", v.empty() ? "none" : v); }
  template <class E>
  void choice(const Info& i, const E& v) const { add(i, "one of: " + names<E>(), "", std::string(nameOf(v))); }
  template <class E>
  void choices(const Info& i, const std::vector<E>& v) const {
    std::string d;
    for (const E& e : v) d += (d.empty() ? "" : ", ") + std::string(nameOf(e));
    add(i, "list of: " + names<E>(), "", "[" + d + "]");
  }
  template <class S>
  void section(const Info& i, const S& s) const { listKeys(s, prefix_ + i.key + ".", rows_); }
  template <class S>
  void optionalSection(const Info& i, const std::optional<S>& s) const {
    add(i, "section (optional)", "", s ? "given" : "none");
    listKeys(s.value_or(S{}), prefix_ + i.key + ".", rows_);
  }
  template <class S>
  void givenSection(const Info& i, const S& s, const bool& given) const {
    add(i, "section (optional)", "", given ? "given" : "none");
    listKeys(s, prefix_ + i.key + ".", rows_);
  }
  /// A value with its own description, `fieldKind(const T*)`, found beside its type, and the keys of
  /// its items if it has any (`listFieldKeys`), under `key[].`.
  template <class T>
  void custom(const Info& i, const T& v) const {
    add(i, fieldKind(&v), "", "see meaning");
    if constexpr (ListsFieldKeys<T>::value) listFieldKeys(v, prefix_ + i.key + "[].", rows_);
  }

 private:
  void add(const Info& i, std::string kind, std::string range, std::string value) const {
    rows_.push_back({prefix_ + i.key, std::move(kind), i.unit, std::move(range),
                     i.required ? "required" : std::move(value), i.meaning});
  }
  static std::string format(double v) { return fmt::format("{:.6g}", v); }
  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  template <class E>
  static std::string names() { return join(namesOf<E>()); }
  std::string prefix_;
  std::vector<KeyRow>& rows_;
};

/// Every key of `s`, its nested sections' keys prefixed with their own.
template <class S>
void listKeys(const S& s, const std::string& prefix, std::vector<KeyRow>& rows) {
  ReferenceLister lister(prefix, rows);
  visitConst(s, lister);
}

template <class S>
std::vector<KeyRow> keysOf(const S& s, const std::string& prefix = "") {
  std::vector<KeyRow> rows;
  listKeys(s, prefix, rows);
  return rows;
}

}  // namespace ridersim::fields
