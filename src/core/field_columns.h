#pragma once
// The columns of a table of runs (a study's sweep.csv), from the result fields marked
// `Info::column()` (core/fields.h): each column's name and where its value lies in the result's JSON
// (core/field_json.h), so that a table is filled from written results (a study's saved records)
// without a path written by hand.
//
//   for (const fields::Column& c : fields::columnsOf(RunResults{})) ... c.name, cellOf(c, summary)
//
// A list contributes its first element's columns, a map each of its entries' (named `<prefix><name>_`),
// an optional section or group those of a default one: the columns are the same for every run, and
// a run without the value has an empty cell.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/fields.h"

namespace ridersim::fields {

/// One column: its name, its place among the columns, and where its value lies in the written JSON.
struct Column {
  std::string name;
  int rank = 0;
  nlohmann::json::json_pointer at;
  std::string meaning;  ///< the field's, after its enclosing section's ("the first trigger: its time")
};

template <class S>
void listColumns(const S& s, const std::string& prefix, int rank, const nlohmann::json::json_pointer& at,
                 std::vector<Column>& out, const std::string& context = "");

/// Appends a Column per marked field, recursing into every section.
class ColumnLister {
 public:
  ColumnLister(std::string prefix, int rank, nlohmann::json::json_pointer at, std::vector<Column>& out,
               std::string context = "")
      : prefix_(std::move(prefix)), rank_(rank), at_(std::move(at)), out_(out), context_(std::move(context)) {}

  template <class T>
  void number(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void optionalNumber(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void integer(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void optionalInteger(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void flag(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void text(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void path(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void choice(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void optionalChoice(const Info& i, const T&) const {
    add(i);
  }
  template <class T>
  void choices(const Info&, const T&) const {}
  template <class T>
  void value(const Info&, const T&) const {}
  template <class T>
  void custom(const Info&, const T&) const {}
  template <class S>
  void section(const Info& i, const S& s) const {
    listColumns(s, prefix_ + i.columnPrefix, rankOf(i), at_ / i.key, out_, i.meaning);
  }
  template <class S>
  void optionalSection(const Info& i, const std::optional<S>& s) const {
    section(i, s.value_or(S{}));
  }
  template <class S>
  void optionalGroup(const Info& i, const std::optional<S>& s) const {
    listColumns(s.value_or(S{}), prefix_ + i.columnPrefix, rankOf(i), at_, out_, i.meaning);
  }
  template <class S>
  void sections(const Info& i, const std::vector<S>& list) const {
    listColumns(list.empty() ? S{} : list.front(), prefix_ + i.columnPrefix, rankOf(i), at_ / i.key / 0, out_,
                i.meaning + ", the first");
  }
  template <class M>
  void sectionMap(const Info& i, const M& named) const {
    for (const auto& [name, s] : named)
      listColumns(s, prefix_ + i.columnPrefix + name + "_", rankOf(i), at_ / i.key / name, out_, i.meaning + ", " + name);
  }

 private:
  int rankOf(const Info& i) const { return i.columnRank != 0 ? i.columnRank : rank_; }
  void add(const Info& i) const {
    if (i.isColumn)
      out_.push_back({prefix_ + (i.columnName.empty() ? i.key : i.columnName), rankOf(i), at_ / i.key,
                      context_.empty() ? i.meaning : context_ + ": " + i.meaning});
  }
  std::string prefix_;
  int rank_;
  nlohmann::json::json_pointer at_;
  std::vector<Column>& out_;
  std::string context_;
};

template <class S>
void listColumns(const S& s, const std::string& prefix, int rank, const nlohmann::json::json_pointer& at,
                 std::vector<Column>& out, const std::string& context) {
  ColumnLister lister(prefix, rank, at, out, context);
  visitConst(s, lister);
}

/// Finds where one field lies in a struct's JSON by its address: the field a caller names in C++
/// (`r.safety.triggered`) rather than by a path string that can drift from the declarations. The type
/// is compared with the address: a section and its first field share one.
template <class Target>
class FieldLocator {
 public:
  FieldLocator(const Target* target, nlohmann::json::json_pointer at, std::optional<nlohmann::json::json_pointer>& found)
      : target_(target), at_(std::move(at)), found_(found) {}

  template <class T>
  void number(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void optionalNumber(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void integer(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void optionalInteger(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void numbers(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void flag(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void text(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void path(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void choice(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void optionalChoice(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void choices(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void value(const Info& i, const T& v) const { leaf(i, v); }
  template <class T>
  void custom(const Info& i, const T& v) const { leaf(i, v); }
  template <class S>
  void section(const Info& i, const S& s) const {
    leaf(i, s);
    within(s, at_ / i.key);
  }
  template <class S>
  void optionalSection(const Info& i, const std::optional<S>& s) const {
    leaf(i, s);
    if (s) within(*s, at_ / i.key);
  }
  template <class S>
  void givenSection(const Info& i, const S& s, const bool&) const { section(i, s); }
  template <class S>
  void optionalGroup(const Info&, const std::optional<S>& s) const {
    if (s) within(*s, at_);
  }
  template <class S>
  void sections(const Info& i, const std::vector<S>& list) const {
    leaf(i, list);
    for (std::size_t k = 0; k < list.size(); ++k) within(list[k], at_ / i.key / k);
  }
  template <class M>
  void sectionMap(const Info& i, const M& named) const {
    leaf(i, named);
    for (const auto& [name, s] : named) within(s, at_ / i.key / name);
  }

 private:
  template <class T>
  void leaf(const Info& i, const T& v) const {
    if constexpr (std::is_same_v<T, Target>)
      if (&v == target_) found_ = at_ / i.key;
  }
  template <class S>
  void within(const S& s, const nlohmann::json::json_pointer& at) const {
    FieldLocator inner(target_, at, found_);
    visitConst(s, inner);
  }
  const Target* target_;
  nlohmann::json::json_pointer at_;
  std::optional<nlohmann::json::json_pointer>& found_;
};

/// Where `member`, a field of `whole` (or of a section within it), lies in `fields::toJson(whole)`:
///
///   static const RunResults r;
///   static const auto at = fields::pointerTo(r, r.safety.triggered);  // "/safety/triggered"
///
/// Throws std::logic_error when `member` is no declared field of `whole`.
template <class S, class T>
nlohmann::json::json_pointer pointerTo(const S& whole, const T& member) {
  std::optional<nlohmann::json::json_pointer> found;
  FieldLocator<T> locator(&member, nlohmann::json::json_pointer(), found);
  visitConst(whole, locator);
  if (!found) throw std::logic_error("pointerTo: not a declared field of the struct");
  return *found;
}

/// The columns of `prototype`'s marked fields, ordered by rank (declaration order within a rank).
template <class S>
std::vector<Column> columnsOf(const S& prototype) {
  std::vector<Column> out;
  listColumns(prototype, "", 0, nlohmann::json::json_pointer(), out);
  std::stable_sort(out.begin(), out.end(), [](const Column& a, const Column& b) { return a.rank < b.rank; });
  return out;
}

}  // namespace ridersim::fields
