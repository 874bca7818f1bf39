// The generic reader of a list of one-of sections (core/field_one_of.h), on test-local kinds: each
// item is read as the kind its one key names, with that kind's units and ranges; an item that is no
// such map, an unknown kind and a value that is no list are reported; the reference lists every
// kind's keys under the list's.

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/field_one_of.h"
#include "core/units.h"

namespace ridersim {
namespace {

struct Wait {
  static constexpr std::string_view kKey = "wait";
  double seconds = 0;
  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"for_s", "how long"}.in("s").within(yaml::Range::closed(0, 10)).mustGive(), seconds);
  }
};

struct Turn {
  static constexpr std::string_view kKey = "turn";
  double angle = 0;            // [rad]
  double rate = 1;             // [rad/s]
  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"by_deg", "how far"}.in("deg", units::kDegree).mustGive(), angle);
    v.number(fields::Info{"rate_deg_per_s", "how fast"}.in("deg/s", units::kDegree), rate);
  }
};

/// What a list of waits and turns read: the kinds in the order given, and their values.
struct Plan {
  std::vector<std::string> kinds;
  std::vector<double> values;
};

Plan readPlan(const std::string& text) {
  yaml::Document doc = yaml::Document::parse(text, "plan.yaml");
  Plan plan;
  struct Add {
    Plan& plan;
    void operator()(std::size_t, const yaml::Node&, const Wait& w) const {
      plan.kinds.push_back("wait");
      plan.values.push_back(w.seconds);
    }
    void operator()(std::size_t, const yaml::Node&, const Turn& t) const {
      plan.kinds.push_back("turn");
      plan.values.push_back(t.angle);
    }
  };
  fields::readOneOfList<Wait, Turn>(doc.root().child("steps"), {"step", "expected a list of steps"}, Add{plan});
  doc.finish();
  return plan;
}

std::string firstErrorOf(const std::string& text) {
  try {
    readPlan(text);
  } catch (const InputError& e) {
    return e.diagnostics().front().key + ": " + e.diagnostics().front().message;
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(FieldOneOf, EachItemIsReadAsTheKindItsKeyNamesInSI) {
  const Plan p = readPlan("steps:\n  - wait: {for_s: 2}\n  - turn: {by_deg: 90}\n  - wait: {for_s: 0.5}\n");
  EXPECT_EQ(p.kinds, (std::vector<std::string>{"wait", "turn", "wait"}));
  ASSERT_EQ(p.values.size(), 3u);
  EXPECT_DOUBLE_EQ(p.values[0], 2);
  EXPECT_DOUBLE_EQ(p.values[1], 90 * units::kDegree);
  EXPECT_DOUBLE_EQ(p.values[2], 0.5);
}

TEST(FieldOneOf, BadItemsAreReportedWithTheKindsAndTheKindsOwnRanges) {
  EXPECT_EQ(firstErrorOf("steps: {wait: {for_s: 1}}\n"), "steps: expected a list of steps");
  EXPECT_EQ(firstErrorOf("steps:\n  - {wait: {for_s: 1}, turn: {by_deg: 1}}\n"),
            "steps[0]: expected one step written as a map with one key: wait or turn");
  EXPECT_NE(firstErrorOf("steps:\n  - wiat: {for_s: 1}\n").find("did you mean 'wait'?"), std::string::npos);
  EXPECT_EQ(firstErrorOf("steps:\n  - wait: {for_s: 11}\n"), "steps[0].wait.for_s: expected a number in [0, 10], found 11");
  EXPECT_NE(firstErrorOf("steps:\n  - turn: {by_deg: 1, rate: 2}\n").find("steps[0].turn.rate"), std::string::npos);
}

TEST(FieldOneOf, TheReferenceListsEveryKindsKeys) {
  std::vector<fields::KeyRow> rows;
  fields::listOneOfKeys<Wait, Turn>("steps[].", rows);
  std::vector<std::string> keys;
  for (const fields::KeyRow& r : rows) keys.push_back(r.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"steps[].wait.for_s", "steps[].turn.by_deg", "steps[].turn.rate_deg_per_s"}));
  EXPECT_EQ(rows[0].defaultValue, "required");
  EXPECT_EQ(rows[2].defaultValue, "57.2958");
}

}  // namespace
}  // namespace ridersim
