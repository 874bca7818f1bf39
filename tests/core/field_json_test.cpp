// fields::toJson (core/field_json.h): an optional value is written, null, or left out (orAbsent).
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "core/field_json.h"

namespace ridersim::fields {
namespace {

struct Listed {
  std::optional<std::vector<std::string>> files;
  std::optional<bool> partial;
  template <class V>
  void fields(V& v) {
    v.value({"files", "written when given, else null"}, files);
    v.value(Info{"partial", "left out when empty"}.orAbsent(), partial);
  }
};

TEST(FieldJson, AGivenOptionalValueIsWrittenAsItsValue) {
  const Listed l{std::vector<std::string>{"a.csv"}, true};
  EXPECT_EQ(toJson(l), nlohmann::json::parse(R"({"files": ["a.csv"], "partial": true})"));
}

TEST(FieldJson, AnEmptyOptionalValueIsNullOrLeftOut) {
  EXPECT_EQ(toJson(Listed{}), nlohmann::json::parse(R"({"files": null})"));
}

}  // namespace
}  // namespace ridersim::fields
