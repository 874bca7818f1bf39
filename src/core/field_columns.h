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
#include <string>
#include <vector>

#include "core/fields.h"

namespace ridersim::fields {

/// One column: its name, its place among the columns, and where its value lies in the written JSON.
struct Column {
  std::string name;
  int rank = 0;
  nlohmann::json::json_pointer at;
};

template <class S>
void listColumns(const S& s, const std::string& prefix, int rank, const nlohmann::json::json_pointer& at,
                 std::vector<Column>& out);

/// Appends a Column per marked field, recursing into every section.
class ColumnLister {
 public:
  ColumnLister(std::string prefix, int rank, nlohmann::json::json_pointer at, std::vector<Column>& out)
      : prefix_(std::move(prefix)), rank_(rank), at_(std::move(at)), out_(out) {}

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
    listColumns(s, prefix_ + i.columnPrefix, rankOf(i), at_ / i.key, out_);
  }
  template <class S>
  void optionalSection(const Info& i, const std::optional<S>& s) const {
    section(i, s.value_or(S{}));
  }
  template <class S>
  void optionalGroup(const Info& i, const std::optional<S>& s) const {
    listColumns(s.value_or(S{}), prefix_ + i.columnPrefix, rankOf(i), at_, out_);
  }
  template <class S>
  void sections(const Info& i, const std::vector<S>& list) const {
    listColumns(list.empty() ? S{} : list.front(), prefix_ + i.columnPrefix, rankOf(i), at_ / i.key / 0, out_);
  }
  template <class M>
  void sectionMap(const Info& i, const M& named) const {
    for (const auto& [name, s] : named)
      listColumns(s, prefix_ + i.columnPrefix + name + "_", rankOf(i), at_ / i.key / name, out_);
  }

 private:
  int rankOf(const Info& i) const { return i.columnRank != 0 ? i.columnRank : rank_; }
  void add(const Info& i) const {
    if (i.isColumn) out_.push_back({prefix_ + (i.columnName.empty() ? i.key : i.columnName), rankOf(i), at_ / i.key});
  }
  std::string prefix_;
  int rank_;
  nlohmann::json::json_pointer at_;
  std::vector<Column>& out_;
};

template <class S>
void listColumns(const S& s, const std::string& prefix, int rank, const nlohmann::json::json_pointer& at,
                 std::vector<Column>& out) {
  ColumnLister lister(prefix, rank, at, out);
  visitConst(s, lister);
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
