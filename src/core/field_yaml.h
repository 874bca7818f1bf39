#pragma once
// Reading declared fields (core/fields.h) from YAML: one generic reader for every settings struct.
//
//   SafetySettings s;                      // the defaults
//   fields::read(root.section("safety"), s);  // keys checked, ranges checked, units converted
//
// A key the struct does not declare is an error with a "did you mean"; a value out of its range names
// the key, the range and the file's line and column (core/yaml_reader.h records them all, so a user
// sees every mistake of a file in one run). An absent key keeps the member's default, an absent
// required key is an error.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "core/fields.h"
#include "core/named_enum.h"
#include "core/paths.h"
#include "core/yaml_reader.h"

namespace ridersim::fields {

/// Collects the keys a struct declares (for yaml::Node::onlyKeys).
class KeyCollector {
 public:
  std::vector<std::string> keys;
  template <class T>
  void number(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void optionalNumber(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void integer(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void optionalInteger(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void numbers(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void flag(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void text(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void path(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void choice(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void choices(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void section(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void optionalSection(const Info& i, T&) { keys.push_back(i.key); }
  template <class T>
  void givenSection(const Info& i, T&, bool&) { keys.push_back(i.key); }
  template <class T>
  void custom(const Info& i, T&) { keys.push_back(i.key); }
};

template <class S>
void read(const yaml::Node& node, S& s);

/// Reads each declared field of one map node into the struct's members.
class YamlReader {
 public:
  explicit YamlReader(const yaml::Node& node) : node_(node) {}

  void number(const Info& i, double& v) const {
    v = i.required ? node_.number(i.key, i.range, i.toSI) : node_.numberOr(i.key, v, i.range, i.toSI);
  }
  void optionalNumber(const Info& i, std::optional<double>& v) const {
    if (node_.has(i.key)) v = node_.number(i.key, i.range, i.toSI);
  }
  template <class Int>
  void integer(const Info& i, Int& v) const {
    if (i.required || node_.has(i.key)) v = static_cast<Int>(node_.integer(i.key, i.range));
  }
  template <class Int>
  void optionalInteger(const Info& i, std::optional<Int>& v) const {
    if (node_.has(i.key)) v = static_cast<Int>(node_.integer(i.key, i.range));
  }
  void numbers(const Info& i, std::vector<double>& v) const {
    if (i.required || node_.has(i.key)) v = node_.numbers(i.key, i.range, i.toSI);
  }
  void flag(const Info& i, bool& v) const { v = i.required ? node_.boolean(i.key) : node_.booleanOr(i.key, v); }
  void text(const Info& i, std::string& v) const {
    if (!i.names.empty())
      v = i.required ? node_.choice(i.key, i.names) : node_.choiceOr(i.key, v, i.names);
    else
      v = i.required ? node_.text(i.key) : node_.textOr(i.key, v);
  }
  /// A file named relative to the file that names it; checked to be a readable file.
  void path(const Info& i, std::string& v) const {
    if (!i.required && !node_.has(i.key)) return;
    v = resolveBeside(node_.file(), node_.text(i.key));
    node_.checkFileAt(i.key, v);
  }
  template <class E>
  void choice(const Info& i, E& v) const {
    if (i.required)
      v = parseName<E>(node_.choice(i.key, namesOf<E>())).value_or(v);
    else
      v = node_.choiceOr(i.key, v);
  }
  /// A list of names of E, each once.
  template <class E>
  void choices(const Info& i, std::vector<E>& v) const {
    if (!node_.has(i.key)) {
      if (i.required) node_.child(i.key);  // records the missing key
      return;
    }
    const yaml::Node list = node_.child(i.key);
    if (!list.isSequence()) {
      list.error("expected a list of " + (i.item.empty() ? describe<E>() : i.item + "s, e.g. " + i.example));
      return;
    }
    v.clear();
    for (std::size_t k = 0; k < list.size(); ++k) {
      const yaml::Node e = list.element(k);
      const std::optional<E> value = e.isScalar() ? parseName<E>(e.asText()) : std::nullopt;
      if (!value)
        e.error("expected one of " + describe<E>());
      else if (std::find(v.begin(), v.end(), *value) != v.end())
        e.error((i.item.empty() ? "" : i.item + " ") + "'" + e.asText() + "' is listed twice");
      else
        v.push_back(*value);
    }
  }
  template <class S>
  void section(const Info& i, S& s) const {
    read(i.required ? node_.child(i.key) : node_.section(i.key), s);
  }
  template <class S>
  void optionalSection(const Info& i, std::optional<S>& s) const {
    if (!node_.has(i.key)) return;
    S value = s.value_or(S{});
    read(node_.child(i.key), value);
    s = std::move(value);
  }
  template <class S>
  void givenSection(const Info& i, S& s, bool& given) const {
    if (!node_.has(i.key)) return;
    given = true;
    read(node_.child(i.key), s);
  }
  /// A value with its own reader, `readField(parent, key, value)`, found beside its type.
  template <class T>
  void custom(const Info& i, T& v) const {
    if (i.required || i.readWhenAbsent || node_.has(i.key)) readField(node_, i.key, v);
  }

 private:
  template <class E>
  static std::string describe() {
    std::string out;
    for (const std::string& n : namesOf<E>()) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  yaml::Node node_;
};

/// Reads `s` from the map `node`: every key must be one that S declares; absent keys keep their defaults.
template <class S>
void read(const yaml::Node& node, S& s) {
  KeyCollector keys;
  s.fields(keys);
  node.onlyKeys(keys.keys);
  YamlReader reader(node);
  s.fields(reader);
}

}  // namespace ridersim::fields
