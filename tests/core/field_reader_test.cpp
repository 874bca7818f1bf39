// The generic reader, writer and reference of declared fields (core/fields.h, field_yaml.h,
// field_json.h, field_reference.h), on test-local structs: what a settings struct declares is read
// from YAML with its unit and range, rejected with the file's line and a suggestion, set by `--set`,
// written as JSON in file units and listed in the key reference, with nothing declared twice.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "core/field_json.h"
#include "core/field_reference.h"
#include "core/field_yaml.h"
#include "core/units.h"

namespace ridersim {

enum class Fruit { Apple, Pear, Plum };

template <>
struct EnumNames<Fruit> {
  static constexpr std::array<std::pair<Fruit, std::string_view>, 3> table{
      {{Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Plum, "plum"}}};
};

namespace {

/// A value with its own reader, writer and description (`custom`): a range "lo..hi".
struct Span {
  double lo = 0, hi = 1;
};

void readField(const yaml::Node& parent, const std::string& key, Span& s) {
  const std::vector<double> v = parent.numbers(key, yaml::Range::any());
  if (v.size() != 2) parent.errorAt(key, "expected [lo, hi]");
  else s = {v[0], v[1]};
}
nlohmann::json fieldJson(const Span& s) { return {s.lo, s.hi}; }
std::string fieldKind(const Span*) { return "[lo, hi]"; }

struct Crate {
  double massKg = 2;
  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"mass_kg", "mass of the crate"}.in("kg").within(yaml::Range::closed(0, 50)), massKg);
  }
};

struct Orchard {
  double height = 0;                 // [m], required
  double lean = 5 * units::kDegree;  // [rad]
  int trees = 3;
  bool fenced = true;
  Fruit fruit = Fruit::Apple;
  std::vector<Fruit> basket{Fruit::Pear};
  Crate crate;
  std::optional<Crate> spare;
  Span season;

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.number(Info{"height_m", "how tall"}.in("m").within(yaml::Range::closed(0.5, 2.5)).mustGive(), height);
    v.number(Info{"lean_deg", "how far it leans"}.in("deg", units::kDegree).within(yaml::Range::closed(0, 30)), lean);
    v.integer(Info{"trees", "how many"}.within(yaml::Range::closed(1, 100)), trees);
    v.flag(Info{"fenced", "whether it is fenced"}, fenced);
    v.choice(Info{"fruit", "what grows"}, fruit);
    v.choices(Info{"basket", "what was picked"}.listed("fruit", "[pear, plum]"), basket);
    v.section(Info{"crate", "the crate"}, crate);
    v.optionalSection(Info{"spare", "a spare crate; none unless given"}, spare);
    v.custom(Info{"season", "from when to when"}, season);
  }
};

/// Reads `text` as an Orchard; the file's diagnostics if any error was recorded.
Orchard readOrchard(const std::string& text, const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  yaml::Document doc = yaml::Document::parse(text, "orchard.yaml");
  for (const auto& [key, value] : sets) doc.set(key, value);
  Orchard o;
  fields::read(doc.root(), o);
  doc.finish();
  return o;
}

/// The first error reading `text` gives.
Diagnostic firstError(const std::string& text) {
  try {
    readOrchard(text);
  } catch (const InputError& e) {
    return e.diagnostics().front();
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(FieldReader, AbsentKeysKeepTheirDefaultsAndGivenOnesAreConvertedToSI) {
  const Orchard o = readOrchard("height_m: 1.5\nlean_deg: 10\nfruit: plum\ncrate: {mass_kg: 7}\n");
  EXPECT_DOUBLE_EQ(o.height, 1.5);
  EXPECT_DOUBLE_EQ(o.lean, 10 * units::kDegree);
  EXPECT_EQ(o.fruit, Fruit::Plum);
  EXPECT_DOUBLE_EQ(o.crate.massKg, 7);
  const Orchard defaults;
  EXPECT_EQ(o.trees, defaults.trees);
  EXPECT_EQ(o.fenced, defaults.fenced);
  EXPECT_EQ(o.basket, defaults.basket);
  EXPECT_FALSE(o.spare.has_value());
}

TEST(FieldReader, AMissingRequiredKeyIsNamed) {
  const Diagnostic d = firstError("lean_deg: 10\n");
  EXPECT_EQ(d.key, "height_m");
  EXPECT_EQ(d.message, "missing required key");
}

TEST(FieldReader, AValueOutOfRangeNamesTheRangeAndTheLine) {
  const Diagnostic d = firstError("height_m: 1.5\nlean_deg: 45\n");
  EXPECT_EQ(d.key, "lean_deg");
  EXPECT_EQ(d.message, "expected a number in [0, 30], found 45");
  EXPECT_EQ(d.line, 2);
}

TEST(FieldReader, AnUnknownKeyGetsTheClosestDeclaredOne) {
  const Diagnostic d = firstError("height_m: 1.5\ncrate: {mass_kgs: 3}\n");
  EXPECT_EQ(d.key, "crate.mass_kgs");
  EXPECT_EQ(d.message, "unknown key; did you mean 'mass_kg'?");
}

TEST(FieldReader, AnEnumerationIsOneOfItsNames) {
  const Diagnostic d = firstError("height_m: 1.5\nfruit: cherry\n");
  EXPECT_EQ(d.key, "fruit");
  EXPECT_NE(d.message.find("'apple', 'pear', 'plum'"), std::string::npos) << d.message;
}

TEST(FieldReader, AListOfNamesIsReadInOrderAndEachOnce) {
  EXPECT_EQ(readOrchard("height_m: 1.5\nbasket: [plum, apple]\n").basket, (std::vector<Fruit>{Fruit::Plum, Fruit::Apple}));
  const Diagnostic twice = firstError("height_m: 1.5\nbasket: [plum, plum]\n");
  EXPECT_EQ(twice.key, "basket[1]");
  EXPECT_EQ(twice.message, "fruit 'plum' is listed twice");
  EXPECT_EQ(firstError("height_m: 1.5\nbasket: plum\n").message, "expected a list of fruits, e.g. [pear, plum]");
}

TEST(FieldReader, AnOptionalSectionIsEmptyUnlessGivenAndThenRead) {
  const Orchard o = readOrchard("height_m: 1.5\nspare: {mass_kg: 4}\n");
  ASSERT_TRUE(o.spare.has_value());
  EXPECT_DOUBLE_EQ(o.spare->massKg, 4);
  EXPECT_EQ(firstError("height_m: 1.5\nspare: {mass_kg: 60}\n").key, "spare.mass_kg");
}

TEST(FieldReader, ACustomValueUsesTheReaderBesideItsType) {
  const Orchard o = readOrchard("height_m: 1.5\nseason: [3, 9]\n");
  EXPECT_DOUBLE_EQ(o.season.lo, 3);
  EXPECT_DOUBLE_EQ(o.season.hi, 9);
  EXPECT_EQ(firstError("height_m: 1.5\nseason: [3]\n").message, "expected [lo, hi]");
}

// The mechanism a new setting uses: declared once, in its struct's fields(), it is loadable from
// YAML, settable by `--set` (which edits the document before the read), written as JSON in its
// file unit and listed by the reference, with no other line anywhere.
TEST(FieldReader, ANewSettingDeclaredInOneStructIsLoadedSetWrittenAndListed) {
  const Orchard file = readOrchard("height_m: 1.5\nlean_deg: 12\n");
  EXPECT_DOUBLE_EQ(file.lean, 12 * units::kDegree);

  const Orchard set = readOrchard("height_m: 1.5\nlean_deg: 12\n", {{"lean_deg", "20"}, {"crate.mass_kg", "9"}});
  EXPECT_DOUBLE_EQ(set.lean, 20 * units::kDegree);
  EXPECT_DOUBLE_EQ(set.crate.massKg, 9);

  const nlohmann::json j = fields::toJson(set);
  EXPECT_DOUBLE_EQ(j.at("lean_deg").get<double>(), 20);  // the file's unit, not radians
  EXPECT_DOUBLE_EQ(j.at("crate").at("mass_kg").get<double>(), 9);
  EXPECT_EQ(j.at("basket"), nlohmann::json({"pear"}));
  EXPECT_TRUE(j.at("spare").is_null());
  EXPECT_EQ(j.at("season"), nlohmann::json({0.0, 1.0}));

  // What it wrote loads back as the same settings.
  const Orchard again = readOrchard(j.dump());
  EXPECT_DOUBLE_EQ(again.lean, set.lean);
  EXPECT_DOUBLE_EQ(again.crate.massKg, set.crate.massKg);

  const std::vector<fields::KeyRow> rows = fields::keysOf(Orchard{});
  auto row = [&](const std::string& key) {
    for (const fields::KeyRow& r : rows)
      if (r.key == key) return r;
    ADD_FAILURE() << "no row " << key;
    return fields::KeyRow{};
  };
  const fields::KeyRow lean = row("lean_deg");
  EXPECT_EQ(lean.unit, "deg");
  EXPECT_EQ(lean.range, "a number in [0, 30]");
  EXPECT_EQ(lean.defaultValue, "5");
  EXPECT_EQ(lean.meaning, "how far it leans");
  EXPECT_EQ(row("height_m").defaultValue, "required");
  EXPECT_EQ(row("spare.mass_kg").range, "a number in [0, 50]");
  EXPECT_EQ(row("fruit").kind, "one of: apple, pear, plum");
  EXPECT_EQ(row("season").kind, "[lo, hi]");
}

}  // namespace
}  // namespace ridersim
