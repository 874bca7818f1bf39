// core/named_enum.h and the name tables of the code: every name reads back as its value, no name is
// given twice, and the spellings files and outputs rely on stay as they are.

#include <gtest/gtest.h>

#include <set>

#include "anthropometry/subject.h"
#include "control/controller_memory.h"
#include "core/run_event_kind.h"
#include "core/side.h"
#include "core/yaml_reader.h"
#include "model/driver_kind.h"
#include "model/integrator_kind.h"
#include "sim/run_status.h"
#include "vehicle/gear_constraint.h"

namespace ridersim {
namespace {

template <class E>
void expectConsistentTable() {
  std::set<std::string> seen;
  for (const std::string& name : namesOf<E>()) {
    EXPECT_TRUE(seen.insert(name).second) << "'" << name << "' twice";
    const std::optional<E> value = parseName<E>(name);
    ASSERT_TRUE(value.has_value()) << name;
    EXPECT_EQ(nameOf(*value), name);
  }
  EXPECT_FALSE(parseName<E>("no such name").has_value());
}

TEST(NamedEnum, EveryTableReadsBackItsNames) {
  expectConsistentTable<Side>();
  expectConsistentTable<model::IntegratorKind>();
  expectConsistentTable<vehicle::GearConstraint>();
  expectConsistentTable<model::DriverKind>();
  expectConsistentTable<control::ControllerMode>();
  expectConsistentTable<sim::RunStatus>();
  expectConsistentTable<RunEventKind>();
  expectConsistentTable<anthropometry::Sex>();
}

TEST(NamedEnum, TheSpellingsOfFilesAndOutputsStay) {
  EXPECT_EQ(namesOf<model::IntegratorKind>(), (std::vector<std::string>{"se2", "rk2", "rk3", "rkm"}));
  EXPECT_EQ(namesOf<vehicle::GearConstraint>(), (std::vector<std::string>{"reduced", "speed", "coordinate"}));
  EXPECT_EQ(namesOf<model::DriverKind>(), (std::vector<std::string>{"segmented", "rigid"}));
  EXPECT_EQ(namesOf<sim::RunStatus>(),
            (std::vector<std::string>{"complete", "fell", "diverged", "integrator_failed", "interrupted", "io_error"}));
  EXPECT_EQ(namesOf<anthropometry::Sex>(), (std::vector<std::string>{"male", "female"}));
  EXPECT_EQ(nameOf(Side::Left), "left");
  EXPECT_EQ(nameOf(RunEventKind::SafetyTriggerPlatformForce), "safety_trigger_platform_force");
  // A value only code uses has no name.
  EXPECT_EQ(nameOf(vehicle::GearConstraint::SpeedCoupler), "?");
}

TEST(NamedEnum, MessagesListNamesQuotedWithTheLastTwoJoinedAsAsked) {
  EXPECT_EQ(joinNames({"male", "female"}), "'male' or 'female'");
  EXPECT_EQ(joinNames({"male", "female", "any"}), "'male', 'female' or 'any'");
  EXPECT_EQ(joinNames({"male", "female"}, ", "), "'male', 'female'");
  EXPECT_EQ(joinNames({"male", "female"}, " or ", ""), "male or female");
  EXPECT_EQ(joinNames({"rk3"}), "'rk3'");
  EXPECT_EQ(joinNames({}), "");
}

TEST(NamedEnum, ALoaderReadsAnEnumByItsNamesAndListsThemWhenWrong) {
  yaml::Document doc = yaml::Document::parse("a: rk3\nb: euler\n", "test.yaml");
  const yaml::Node root = doc.root();
  EXPECT_EQ(root.choiceOr("a", model::IntegratorKind::SemiExplicitEuler2), model::IntegratorKind::RungeKutta3);
  EXPECT_EQ(root.choiceOr("missing", model::IntegratorKind::RungeKutta2), model::IntegratorKind::RungeKutta2);
  EXPECT_EQ(root.choiceOr("b", model::IntegratorKind::RungeKutta2), model::IntegratorKind::RungeKutta2);
  try {
    doc.finish();
    FAIL() << "expected an error for 'euler'";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(e.diagnostics().front().message.find("'se2', 'rk2', 'rk3', 'rkm'"), std::string::npos)
        << e.diagnostics().front().message;
  }
}

}  // namespace
}  // namespace ridersim
