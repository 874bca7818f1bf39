// fields::pointerTo (core/field_columns.h): a field named in C++ is found where toJson writes it.
#include <gtest/gtest.h>

#include <optional>

#include "core/field_columns.h"
#include "core/field_json.h"

namespace ridersim::fields {
namespace {

struct Inner {
  bool on = false;  // first: at the section's own address
  double level = 0;
  template <class V>
  void fields(V& v) {
    v.flag({"on", "switched on"}, on);
    v.number({"level", "how high"}, level);
  }
};

struct Outer {
  double top = 0;
  Inner inner;
  std::optional<Inner> grouped = Inner{};
  template <class V>
  void fields(V& v) {
    v.number({"top", "at the top"}, top);
    v.section({"inner", "a section"}, inner);
    v.optionalGroup({"grouped", "written into the enclosing object"}, grouped);
  }
};

TEST(FieldLocator, FindsANestedFieldWhereTheWriterPutsIt) {
  Outer o;
  o.inner.level = 7;
  const nlohmann::json::json_pointer at = pointerTo(o, o.inner.level);
  EXPECT_EQ(at.to_string(), "/inner/level");
  EXPECT_EQ(toJson(o).at(at).get<double>(), 7);
}

TEST(FieldLocator, TellsASectionFromItsFirstField) {
  const Outer o;
  EXPECT_EQ(pointerTo(o, o.inner).to_string(), "/inner");
  EXPECT_EQ(pointerTo(o, o.inner.on).to_string(), "/inner/on");
}

TEST(FieldLocator, AGroupsFieldsLieInTheEnclosingObject) {
  const Outer o;
  EXPECT_EQ(pointerTo(o, o.grouped->level).to_string(), "/level");
}

TEST(FieldLocator, AnUndeclaredFieldIsAnError) {
  const Outer o;
  const double elsewhere = 0;
  EXPECT_THROW(pointerTo(o, elsewhere), std::logic_error);
}

}  // namespace
}  // namespace ridersim::fields
