// The parsed document's size is bounded before anything walks it (core/yaml_bounds.h), and what a
// message echoes is safe to print (core/utf8.h, terminalSafe).

#include <gtest/gtest.h>

#include <string>

#include "core/diagnostics.h"
#include "core/utf8.h"
#include "core/yaml_bounds.h"
#include "core/yaml_reader.h"

namespace ridersim::yaml {
namespace {

/// Levels of ten aliases of the level below: 10^levels values once expanded, in `levels` + 1 lines.
std::string aliasLevels(int levels) {
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= levels; ++k) {
    text += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", *l" : "*l") + std::to_string(k - 1);
    text += "]\n";
  }
  return text;
}

std::string refusal(const std::string& text) {
  try {
    Document::parse(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlBounds, AliasesThatMultiplyAreRefusedNamingTheFileAndLine) {
  // 10^5 values pass: the walk counts, it does not refuse aliases as such.
  EXPECT_EQ(refusal(aliasLevels(4)), "");
  const std::string message = refusal(aliasLevels(8));  // 10^9
  EXPECT_NE(message.find("t.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("once its aliases (*name) are expanded"), std::string::npos) << message;
}

TEST(YamlBounds, TheBoundSitsBetweenLevelsFiveAndSix) {
  // Level k names 10^(k+1) values: levels 0-5 name about 1.2 million, under the 4 million cap;
  // level 6 alone names 10^7. A bound off by a factor of ten either way fails one of the two.
  EXPECT_EQ(refusal(aliasLevels(5)), "");
  EXPECT_NE(refusal(aliasLevels(6)), "");
}

TEST(YamlBounds, ALegalLargeListPasses) {
  std::string text = "x_m: [";
  for (int i = 0; i < 250000; ++i) text += (i ? ", " : "") + std::to_string(i);
  text += "]\n";
  EXPECT_EQ(refusal(text), "");
}

TEST(YamlBounds, ANodeThatContainsItselfIsRefusedAtItsAnchor) {
  const std::string message = refusal("name: x\ndriver: &d\n  again: *d\n");
  EXPECT_NE(message.find("t.yaml:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("is used inside its own value"), std::string::npos) << message;
  EXPECT_NE(refusal("s: &s [1, [2, *s]]\n"), "");
}

TEST(YamlBounds, NestingIsBounded) {
  const auto nested = [](int depth) { return "x: " + std::string(depth, '[') + std::string(depth, ']') + "\n"; };
  EXPECT_EQ(refusal(nested(kMaxDepth - 2)), "");
  EXPECT_NE(refusal(nested(kMaxDepth + 1)).find("levels deep"), std::string::npos);
}

TEST(YamlBounds, AnOverrideValueIsBoundedToo) {
  Document doc = Document::parse("name: x\n", "t.yaml");
  EXPECT_THROW(doc.set("description", "[&a [x, x, x, x, x, x, x, x, x, x], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], "
                                      "&c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], "
                                      "&e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], "
                                      "&g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]]"),
               InputError);
}

// 300 000 values out of range: every one is found, the first kMaxListed are listed and the rest
// counted in one closing line. Finding repeats was a linear scan per diagnostic (quadratic: 240 000
// took a minute); a counting test cannot time it, so it checks what the cap promises.
TEST(DiagnosticsCap, ManyErrorsAreListedUpToTheCapAndCounted) {
  std::string text = "v: [";
  for (int i = 0; i < 300000; ++i) text += i ? ",-1" : "-1";
  text += "]\n";
  Document doc = Document::parse(text, "t.yaml");
  doc.root().numbers("v", Range::atLeast(0));
  try {
    doc.finish();
    FAIL() << "300 000 negative values were accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), Diagnostics::kMaxListed + 1);
    EXPECT_NE(e.diagnostics().back().message.find("and 299900 more error(s)"), std::string::npos)
        << e.diagnostics().back().message;
  }
}

TEST(TerminalSafe, ControlCharactersAreEscapedAndTextIsKept) {
  EXPECT_EQ(utf8::terminalSafe("plain ±€"), "plain ±€");
  EXPECT_EQ(utf8::terminalSafe("a\x1b" "cb"), "a\\x1Bcb");           // ESC c: a terminal reset
  EXPECT_EQ(utf8::terminalSafe("a\x7f"), "a\\x7F");                    // DEL
  EXPECT_EQ(utf8::terminalSafe("a\xc2\x9b" "31m"), "a\\u009B31m");     // C1 CSI, as UTF-8
  EXPECT_EQ(utf8::terminalSafe("bad \xff"), "bad \\xFF");              // not UTF-8
  EXPECT_EQ(utf8::terminalSafe("two\nlines"), "two\\x0Alines");
  EXPECT_EQ(utf8::terminalSafe("two\nlines\tok", true), "two\nlines\tok");
}

TEST(TerminalSafe, ADiagnosticEscapesItsKeyAndMessage) {
  Diagnostic d;
  d.file = "--set k\x1b]0;x\x07=1";
  d.key = "k\x1b]0;x\x07";
  d.message = "unknown key 'k\x1b]0;x\x07'";
  const std::string line = d.format();
  EXPECT_EQ(line.find('\x1b'), std::string::npos) << line;
  EXPECT_EQ(line.find('\x07'), std::string::npos) << line;
  EXPECT_NE(line.find("k\\x1B]0;x\\x07"), std::string::npos) << line;
}

}  // namespace
}  // namespace ridersim::yaml
