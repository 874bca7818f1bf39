#pragma once
// A list whose items are each one of several kinds of section, an item written as a map with one key
// that names its kind: a reference profile's segments (`- hold: {duration_s: 1}`), a scenario's
// disturbances (`- push: {force_N: 80, ...}`). Each kind is a struct with its key
// (`static constexpr std::string_view kKey`) and its fields (core/fields.h), so one generic reader reads
// every kind's keys with their ranges and messages, and the reference (core/field_reference.h) lists
// every kind's keys under `<list>[].<kind>.`.
//
// The list itself stays a custom value (core/fields.h) of the struct that holds it: what a run does with
// the items (a profile built from its segments, forces checked against the run's duration) and how
// it is written back are the holder's.

#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "core/field_reference.h"
#include "core/field_yaml.h"
#include "core/yaml_reader.h"

namespace ridersim::fields {

/// How a list's messages name it: its item ("segment") and what a value that is not a list gets told.
struct OneOfText {
  std::string item;
  std::string notAList;
};

namespace detail {

template <class... Kinds>
std::vector<std::string> kindKeys() {
  return {std::string(Kinds::kKey)...};
}

/// "a, b or c"
inline std::string alternatives(const std::vector<std::string>& keys) {
  std::string out;
  for (std::size_t k = 0; k < keys.size(); ++k)
    out += (k == 0 ? "" : k + 1 == keys.size() ? " or " : ", ") + keys[k];
  return out;
}

/// Reads `section` as the kind named `key` (one of Kinds, checked by the caller), starting from that
/// kind's prototype, and hands it on.
template <class Kind, class... Rest, class OnItem, class Prototypes>
void readKind(const std::string& key, std::size_t index, const yaml::Node& section, OnItem& onItem,
              const Prototypes& prototypes) {
  if (key == Kind::kKey) {
    Kind value = std::get<Kind>(prototypes);
    read(section, value);
    onItem(index, section, value);
  } else if constexpr (sizeof...(Rest) > 0) {
    readKind<Rest...>(key, index, section, onItem, prototypes);
  }
}

}  // namespace detail

/// Reads every item of `list`, each a map with one key among Kinds' keys, into a copy of that kind's
/// prototype (its keys, ranges and units checked by its fields; a prototype carries what a range
/// depends on, such as the run's duration), then calls `onItem(index, itemSection, kind)` for the
/// checks and uses that only the holder knows. Items that are not such a map are reported and skipped.
template <class... Kinds, class OnItem>
void readOneOfList(const yaml::Node& list, const OneOfText& text, OnItem&& onItem,
                   const std::tuple<Kinds...>& prototypes) {
  const std::vector<std::string> keys = detail::kindKeys<Kinds...>();
  if (!list.isSequence()) {
    list.error(text.notAList);
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const yaml::Node item = list.element(i);
    if (!item.isMap() || item.size() != 1) {
      item.error("expected one " + text.item + " written as a map with one key: " + detail::alternatives(keys));
      continue;
    }
    item.onlyKeys(keys);
    const std::string key = item.keys().front();
    detail::readKind<Kinds...>(key, i, item.child(key), onItem, prototypes);
  }
}

/// readOneOfList() with default-constructed prototypes.
template <class... Kinds, class OnItem>
void readOneOfList(const yaml::Node& list, const OneOfText& text, OnItem&& onItem) {
  readOneOfList(list, text, std::forward<OnItem>(onItem), std::tuple<Kinds...>{});
}

/// The reference rows of every kind's keys, under `prefix` (e.g. "setpoint.speed[].") and the kind's key.
template <class... Kinds>
void listOneOfKeys(const std::string& prefix, std::vector<KeyRow>& rows) {
  (listKeys(Kinds{}, prefix + std::string(Kinds::kKey) + ".", rows), ...);
}

}  // namespace ridersim::fields
