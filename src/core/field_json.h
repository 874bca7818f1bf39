#pragma once
// Writing declared fields (core/fields.h) as JSON: a scenario written back into summary.json in its
// file's keys and units (so it loads again), and every result struct of a run.
//
//   nlohmann::json j = fields::toJson(settings);
//
// Numbers are written in the file unit their key names (value / toSI, or × fromSI for a result); an
// empty optional is null (or left out: Info::orAbsent); an enumeration is its name.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/fields.h"
#include "core/named_enum.h"

namespace ridersim::fields {

template <class S>
nlohmann::json toJson(const S& s);

/// Writes each declared field of a struct into one JSON object.
class JsonWriter {
 public:
  explicit JsonWriter(nlohmann::json& out) : out_(out) {}

  void number(const Info& i, const double& v) const { out_[i.key] = i.fileValue(v); }
  void optionalNumber(const Info& i, const std::optional<double>& v) const {
    if (v) out_[i.key] = i.fileValue(*v);
    else if (!i.absentWhenEmpty) out_[i.key] = nullptr;
  }
  template <class Int>
  void integer(const Info& i, const Int& v) const { out_[i.key] = v; }
  template <class Int>
  void optionalInteger(const Info& i, const std::optional<Int>& v) const {
    if (v) out_[i.key] = *v;
    else if (!i.absentWhenEmpty) out_[i.key] = nullptr;
  }
  void numbers(const Info& i, const std::vector<double>& v) const {
    nlohmann::json list = nlohmann::json::array();
    for (double x : v) list.push_back(i.fileValue(x));
    out_[i.key] = list;
  }
  void flag(const Info& i, const bool& v) const { out_[i.key] = v; }
  void text(const Info& i, const std::string& v) const { out_[i.key] = v; }
  void path(const Info& i, const std::string& v) const { out_[i.key] = v; }
  template <class E>
  void choice(const Info& i, const E& v) const { out_[i.key] = std::string(nameOf(v)); }
  template <class E>
  void optionalChoice(const Info& i, const std::optional<E>& v) const {
    if (v) out_[i.key] = std::string(nameOf(*v));
    else if (!i.absentWhenEmpty) out_[i.key] = nullptr;
  }
  template <class E>
  void choices(const Info& i, const std::vector<E>& v) const {
    nlohmann::json list = nlohmann::json::array();
    for (const E& e : v) list.push_back(std::string(nameOf(e)));
    out_[i.key] = list;
  }
  template <class S>
  void section(const Info& i, const S& s) const { out_[i.key] = toJson(s); }
  template <class S>
  void optionalSection(const Info& i, const std::optional<S>& s) const {
    if (s) out_[i.key] = toJson(*s);
    else if (!i.absentWhenEmpty) out_[i.key] = nullptr;
  }
  template <class T>
  void value(const Info& i, const T& v) const { out_[i.key] = v; }
  /// An optional value: null when empty, or left out (Info::orAbsent).
  template <class T>
  void value(const Info& i, const std::optional<T>& v) const {
    if (v) out_[i.key] = *v;
    else if (!i.absentWhenEmpty) out_[i.key] = nullptr;
  }
  template <class S>
  void sections(const Info& i, const std::vector<S>& list) const {
    nlohmann::json out = nlohmann::json::array();
    for (const S& s : list) out.push_back(toJson(s));
    out_[i.key] = out;
  }
  template <class M>
  void sectionMap(const Info& i, const M& named) const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, s] : named) out[name] = toJson(s);
    out_[i.key] = out;
  }
  template <class S>
  void optionalGroup(const Info&, const std::optional<S>& s) const {
    if (s) visitConst(*s, *this);
  }
  template <class S>
  void givenSection(const Info& i, const S& s, const bool& given) const {
    out_[i.key] = given ? toJson(s) : nlohmann::json(nullptr);
  }
  /// A value with its own writer, `fieldJson(value)`, found beside its type.
  template <class T>
  void custom(const Info& i, const T& v) const { out_[i.key] = fieldJson(v); }

 private:
  nlohmann::json& out_;
};

/// `s` as a JSON object (keys sorted, as nlohmann::json keeps them).
template <class S>
nlohmann::json toJson(const S& s) {
  nlohmann::json out = nlohmann::json::object();
  JsonWriter writer(out);
  visitConst(s, writer);
  return out;
}

}  // namespace ridersim::fields
