#pragma once
// Writing declared fields (core/fields.h) as JSON: a scenario written back into summary.json in its
// file's keys and units (so it loads again), and every result struct of a run.
//
//   nlohmann::json j = fields::toJson(settings);
//
// Numbers are written in the file unit their key names (value / toSI); an empty optional is null;
// an enumeration is its name.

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

  void number(const Info& i, const double& v) const { out_[i.key] = v / i.toSI; }
  void optionalNumber(const Info& i, const std::optional<double>& v) const {
    out_[i.key] = v ? nlohmann::json(*v / i.toSI) : nlohmann::json(nullptr);
  }
  template <class Int>
  void integer(const Info& i, const Int& v) const { out_[i.key] = v; }
  template <class Int>
  void optionalInteger(const Info& i, const std::optional<Int>& v) const {
    out_[i.key] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  }
  void numbers(const Info& i, const std::vector<double>& v) const {
    nlohmann::json list = nlohmann::json::array();
    for (double x : v) list.push_back(x / i.toSI);
    out_[i.key] = list;
  }
  void flag(const Info& i, const bool& v) const { out_[i.key] = v; }
  void text(const Info& i, const std::string& v) const { out_[i.key] = v; }
  void path(const Info& i, const std::string& v) const { out_[i.key] = v; }
  template <class E>
  void choice(const Info& i, const E& v) const { out_[i.key] = std::string(nameOf(v)); }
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
    out_[i.key] = s ? toJson(*s) : nlohmann::json(nullptr);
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
