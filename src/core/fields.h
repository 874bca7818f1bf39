#pragma once
// Fields declared once: a settings or result struct lists its fields in one member template,
//
//   struct TorqueHeadroomSettings {
//     bool enabled = false;
//     double warningShare = 0.8;  // [1]
//     template <class V> void fields(V& v) {
//       v.flag({"enabled", "warn, then cap the speed, when the motors near saturation"}, enabled);
//       v.number(fields::Info{"warning_percent_peak", "|command| / peak torque for the warning"}
//                    .in("%", 0.01).within(yaml::Range::closed(10, 100)), warningShare);
//     }
//   };
//
// and every use walks that list with a visitor: reading YAML (core/field_yaml.h: the file's keys, ranges
// and messages), writing JSON (core/field_json.h: a scenario written back into summary.json, a result),
// listing the reference of every key (core/field_reference.h: `ridersim keys`), the columns of a table.
// The default of a setting is its member initialiser, so a struct built in C++ is a valid one; the
// key, its unit, its range and its meaning stand beside it here and nowhere else (Drake's
// `Serialize(Archive*)` is the same idea).
//
// A visitor has one member per kind of field, each taking the field's Info and a reference:
//   number(Info, double&)                    a quantity; `in(unit, toSI)` converts at the file boundary
//   optionalNumber(Info, std::optional<double>&)   absent: empty (the default is someone else's)
//   integer(Info, Int&)                      any integral type (whole numbers within the range)
//   optionalInteger(Info, std::optional<Int>&)
//   numbers(Info, std::vector<double>&)      a list of quantities, each within the range
//   flag(Info, bool&)
//   text(Info, std::string&)                 free text, or one of `Info::among(names)` (a list known at run time)
//   path(Info, std::string&)                 a file, resolved beside the file that names it
//   choice(Info, E&)                         an enumeration with a name table (core/named_enum.h)
//   choices(Info, std::vector<E>&)           a list of such values
//   section(Info, S&)                        a nested struct with its own fields()
//   optionalSection(Info, std::optional<S>&) absent: empty
//   givenSection(Info, S&, bool& given)      absent: S's defaults and given = false; present: given = true
//                                            (a component whose section switches it on: a vehicle fault)
//   custom(Info, T&)                         a value with its own read/write (see below)
// Results (written, never read from a file) have four more kinds, which only writers implement:
//   value(Info, T&)                          anything nlohmann::json converts (a row of gains, a map of
//                                            peaks by joint, a list of warnings)
//   sections(Info, std::vector<S>&)          a list of structs (one per step of the ground, per push)
//   sectionMap(Info, M&)                     structs by name, M a map or a vector of (name, struct)
//                                            pairs (per joint, per wheel, per detector)
//   optionalChoice(Info, std::optional<E>&)  an enumeration or nothing
//   optionalGroup(Info, std::optional<S>&)   fields present together or not at all, written into the
//                                            enclosing object (the group's key names it nowhere else)
// and three flags on Info: `column(rank, name)` / `columns(rank, prefix)` make a field (or a section's
// marked fields) columns of a table of runs (core/field_columns.h); `out(unit, fromSI)` writes SI × fromSI (an output unit's own factor, e.g.
// units::kDegreesPerRadian, so the number is the one computed by that multiplication), and
// `orAbsent()` leaves an empty optional out of the output instead of writing null.
// Writers take the struct as const and call fields() on a const_cast copy of the reference: a writer
// never modifies (visitConst below).
//
// A custom value (a speed profile, a list of disturbances, poles) provides, found by argument-dependent
// lookup beside its type: `void readField(const yaml::Node& parent, const std::string& key, T&)`,
// `nlohmann::json fieldJson(const T&)` and `std::string fieldKind(const T*)` (what the reference says
// the value is, e.g. "a list of segments: hold, ramp, step, table").

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/yaml_reader.h"

namespace ridersim::fields {

/// What one field is: its key in files and outputs, its meaning, the unit its file value is in and the
/// factor to SI, the range a file value must lie in, and whether a file must give it.
struct Info {
  std::string key;
  std::string meaning;
  std::string unit;      ///< as written in files ("m/s", "deg", "%", "N"); empty: none or [1]
  double toSI = 1;       ///< file value × toSI = the value inside ridersim
  yaml::Range range = yaml::Range::any();  ///< of the file value
  bool required = false;
  double fromSI = 0;     ///< results: written as value × fromSI when set (else value / toSI)
  bool absentWhenEmpty = false;  ///< results: an empty optional is left out, not written as null
  /// Results: a column of a table of runs (a study's sweep.csv, core/field_columns.h), named
  /// `columnName` (empty: the key) after the prefixes of the sections around it, placed by `columnRank`
  /// (a section's rank is its fields'; equal ranks keep the declaration order).
  bool isColumn = false;
  std::string columnName;
  std::string columnPrefix;  ///< of a section's (a list's first element's, a map's entries') columns
  int columnRank = 0;
  /// A text field's accepted values (empty: any text); for names known only at run time, such as the
  /// shipped tables. An enumeration is a choice() instead.
  std::vector<std::string> names;
  /// A list's item, for messages ("detector": "expected a list of detectors, e.g. [absolute, rate]",
  /// "detector 'rate' is listed twice"); empty: the list is described by its names.
  std::string item, example;
  /// A custom value whose reader runs even when its key is absent (it sets its own default from other
  /// settings, or checks that exactly one of two keys is given).
  bool readWhenAbsent = false;

  Info(std::string key_, std::string meaning_) : key(std::move(key_)), meaning(std::move(meaning_)) {}
  /// The unit a file gives the value in and its factor to SI (e.g. "deg", units::kDegree).
  Info in(std::string unit_, double toSI_ = 1) const {
    Info i = *this;
    i.unit = std::move(unit_);
    i.toSI = toSI_;
    return i;
  }
  Info within(const yaml::Range& r) const {
    Info i = *this;
    i.range = r;
    return i;
  }
  /// A result written in `unit_` as SI value × `fromSI_` (e.g. "deg", units::kDegreesPerRadian).
  Info out(std::string unit_, double fromSI_) const {
    Info i = *this;
    i.unit = std::move(unit_);
    i.fromSI = fromSI_;
    i.toSI = 1 / fromSI_;
    return i;
  }
  /// An empty optional is left out of a written result (rather than written as null).
  Info orAbsent() const {
    Info i = *this;
    i.absentWhenEmpty = true;
    return i;
  }
  /// A result that is a column of a table of runs (see isColumn).
  Info column(int rank = 0, std::string name = "") const {
    Info i = *this;
    i.isColumn = true;
    i.columnRank = rank;
    i.columnName = std::move(name);
    return i;
  }
  /// A section whose columns are ranked `rank` (unless they say otherwise) and named after `prefix`.
  Info columns(int rank, std::string prefix = "") const {
    Info i = *this;
    i.columnRank = rank;
    i.columnPrefix = std::move(prefix);
    return i;
  }
  /// A value in SI as its file or output unit gives it.
  double fileValue(double si) const { return fromSI != 0 ? si * fromSI : si / toSI; }
  Info among(std::vector<std::string> names_) const {
    Info i = *this;
    i.names = std::move(names_);
    return i;
  }
  Info listed(std::string item_, std::string example_) const {
    Info i = *this;
    i.item = std::move(item_);
    i.example = std::move(example_);
    return i;
  }
  Info readEvenIfAbsent() const {
    Info i = *this;
    i.readWhenAbsent = true;
    return i;
  }
  /// A file must give it: it has no meaningful default (a subject's height, a run's duration).
  Info mustGive() const {
    Info i = *this;
    i.required = true;
    return i;
  }
};

/// Calls `s.fields(v)` on a struct held as const, for visitors that only read the values.
template <class S, class V>
void visitConst(const S& s, V& v) {
  const_cast<S&>(s).fields(v);
}

}  // namespace ridersim::fields
