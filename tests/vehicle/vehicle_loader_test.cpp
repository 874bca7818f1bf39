// bodies/vehicle.yaml -> VehicleSpec: every value of the paper in SI, and bad files rejected.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/paths.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

std::string shippedText() {
  std::ifstream in(dataPath("bodies/vehicle.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The shipped file with the first line matching `pattern` replaced by `replacement`.
std::string edited(const std::string& pattern, const std::string& replacement) {
  const std::string text = shippedText();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern not found: " << pattern;
  return out;
}

/// The keys named by the errors of parsing `text`.
std::vector<std::string> errorKeys(const std::string& text) {
  std::vector<std::string> keys;
  try {
    vehicle::parseVehicleSpec(text, "vehicle.yaml");
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics())
      if (d.severity == Diagnostic::Severity::Error) keys.push_back(d.key);
  }
  return keys;
}

TEST(VehicleLoader, ShippedFileHoldsThePapersValuesInSI) {
  const vehicle::LoadedVehicle v = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml"));
  const vehicle::VehicleSpec& s = v.spec;
  EXPECT_TRUE(v.warnings.empty());
  // Table I
  EXPECT_DOUBLE_EQ(s.motor.ratedPower, 780);
  EXPECT_DOUBLE_EQ(s.motor.ratedTorque, 6.8);
  EXPECT_NEAR(s.motor.ratedSpeed, 2050 * 2 * M_PI / 60, 1e-9);
  EXPECT_DOUBLE_EQ(s.transmission.gearboxRatio, 10);
  EXPECT_DOUBLE_EQ(s.transmission.beltRatio, 1.18);
  EXPECT_NEAR(s.transmission.totalRatio(), 11.8, 1e-12);
  // Table IV and section V
  EXPECT_DOUBLE_EQ(s.lumped.mass, 89);
  EXPECT_DOUBLE_EQ(s.lumped.inertia, 30.19);
  EXPECT_DOUBLE_EQ(s.lumped.comAboveAxle, 0.71);
  EXPECT_DOUBLE_EQ(s.wheel.mass, 3);
  EXPECT_DOUBLE_EQ(s.wheel.spinInertia, 0.07);
  EXPECT_DOUBLE_EQ(s.wheel.radius, 0.22);
  EXPECT_DOUBLE_EQ(s.driverLump.mass, 67);
  EXPECT_DOUBLE_EQ(s.driverLump.inertia, 11.70);
  // Table II, converted: 206 N/mm^1.1 at 1 mm gives 206 N.
  const vehicle::TireSpec& paper = s.tireSet("paper-table-II");
  EXPECT_NEAR(paper.verticalStiffness * std::pow(1e-3, paper.verticalExponent), 206, 1e-9);
  EXPECT_DOUBLE_EQ(paper.verticalExponent, 1.1);
  EXPECT_NEAR(paper.verticalDamping, 2060, 1e-9);
  EXPECT_NEAR(paper.lateralStiffness, 50000, 1e-9);
  EXPECT_NEAR(paper.corneringCoefficient, 50 * 180 / M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(paper.muStatic, 0.95);
  EXPECT_DOUBLE_EQ(paper.muDynamic, 0.75);
  EXPECT_NEAR(paper.vMuStatic, 3.0, 1e-12);
  EXPECT_NEAR(paper.vMuDynamic, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(paper.rollingResistance, 0.01);
  // Additions of the 3D model (sources in the file's comments).
  EXPECT_DOUBLE_EQ(s.driverLump.comAboveAxle, 0.971);
  EXPECT_DOUBLE_EQ(s.driverLump.rollInertia, 12.18);
  EXPECT_DOUBLE_EQ(s.driverLump.yawInertia, 1.568);
  EXPECT_DOUBLE_EQ(s.motor.rotorMass, 1.1);
  EXPECT_NEAR(s.motor.speedLimitTaper, 100 * 2 * M_PI / 60, 1e-9);
  EXPECT_EQ(s.sensors.encoderCountsPerRev, 0);
  EXPECT_NEAR(paper.standstillSpeed, 0.1, 1e-12);
  EXPECT_NEAR(paper.rollingStandstillSpeed, 0.02, 1e-12);  // a key of its own, in mm/s
  // The default set differs only in its transition speeds.
  EXPECT_EQ(s.defaultTire().name, "rubber");
  EXPECT_NEAR(s.defaultTire().vMuStatic, 0.13, 1e-12);
  EXPECT_NEAR(s.defaultTire().vMuDynamic, 1.0, 1e-12);
}

TEST(VehicleLoader, MissingKeyIsNamed) {
  const auto keys = errorKeys(edited(R"(\n  radius_m: 0.22[^\n]*)", ""));
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], "wheel.radius_m");
}

TEST(VehicleLoader, MisspelledKeyIsNamedWithASuggestion) {
  try {
    vehicle::parseVehicleSpec(edited("rated_torque_Nm:", "rated_torqe_Nm:"), "vehicle.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("motor.rated_torqe_Nm"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'rated_torque_Nm'"), std::string::npos) << what;
    EXPECT_NE(what.find("motor.rated_torque_Nm: missing"), std::string::npos) << what;
  }
}

TEST(VehicleLoader, BadValuesAreRejectedNamingTheKey) {
  struct Case { const char* pattern; const char* replacement; const char* key; };
  const Case cases[] = {
      {"  mass_kg: 3\n", "  mass_kg: -3\n", "wheel.mass_kg"},
      {"  mass_kg: 89", "  mass_kg: 0", "lumped.mass_kg"},
      {"  radius_m: 0.22", "  radius_m: 0", "wheel.radius_m"},
      {"gearbox_ratio: 10", "gearbox_ratio: -10", "transmission.gearbox_ratio"},
      {"belt_ratio: 1.18", "belt_ratio: ten", "transmission.belt_ratio"},
      {"vertical_stiffness_N_per_mm: 206", "vertical_stiffness_N_per_mm: -206",
       "tires.sets.paper-table-II.vertical_stiffness_N_per_mm"},
      {"vertical_exponent: 1.1", "vertical_exponent: 0", "tires.sets.paper-table-II.vertical_exponent"},
      {"v_mu_dynamic_mm_per_s: 6000", "v_mu_dynamic_mm_per_s: 2000",
       "tires.sets.paper-table-II.v_mu_dynamic_mm_per_s"},
      {"default: rubber", "default: rubbr", "tires.default"},
      {"  mass_kg: 67", "  mass_kg: 95", "driver_lumped"},
      {"belt_ratio: 1.18", "belt_ratio: -1.18", "transmission.belt_ratio"},
      {"vertical_exponent: 1.1", "vertical_exponent: -0.5", "tires.sets.paper-table-II.vertical_exponent"},
      {"v_mu_dynamic_mm_per_s: 6000", "v_mu_dynamic_mm_per_s: 3000",
       "tires.sets.paper-table-II.v_mu_dynamic_mm_per_s"},
      {"standstill_speed_mm_per_s: 100", "standstill_speed_mm_per_s: 0",
       "tires.sets.paper-table-II.standstill_speed_mm_per_s"},
      // J too small to leave the chassis any pitch inertia once the driver is taken out.
      {"  inertia_kgm2: 30.19", "  inertia_kgm2: 25", "lumped.inertia_kgm2"},
      {"roll_inertia_kgm2: 12.18", "roll_inertia_kgm2: 20", "driver_lumped.roll_inertia_kgm2"},
      {"speed_limit_taper_rpm: 100", "speed_limit_taper_rpm: 3000", "motor.speed_limit_taper_rpm"},
      {"rotor_mass_kg: 1.1", "rotor_mass_kg: 12", "motor.rotor_mass_kg"},
      {"encoder_counts_per_rev: 0", "encoder_counts_per_rev: -4", "sensors.encoder_counts_per_rev"},
  };
  for (const Case& c : cases) {
    const auto keys = errorKeys(edited(c.pattern, c.replacement));
    ASSERT_EQ(keys.size(), 1u) << c.replacement;
    EXPECT_EQ(keys[0], c.key) << c.replacement;
  }
}

TEST(VehicleLoader, TheRollingResistanceReadsAStandstillSpeedOfItsOwnInMillimetresPerSecond) {
  // The first set, paper-table-II, gives one (its line carries no comment, the other sets' do).
  const std::string own = "rolling_standstill_speed_mm_per_s: 20\n";
  const vehicle::TireSpec t =
      vehicle::parseVehicleSpec(edited(own, "rolling_standstill_speed_mm_per_s: 35\n"), "vehicle.yaml")
          .spec.tireSet("paper-table-II");
  EXPECT_NEAR(t.rollingStandstillSpeed, 0.035, 1e-15);
  EXPECT_NEAR(t.standstillSpeed, 0.1, 1e-15);
  // Without one it is the slip angle's.
  const vehicle::TireSpec shared =
      vehicle::parseVehicleSpec(edited("      " + own, ""), "vehicle.yaml").spec.tireSet("paper-table-II");
  EXPECT_EQ(shared.rollingStandstillSpeed, shared.standstillSpeed);
  const auto keys = errorKeys(edited(own, "rolling_standstill_speed_mm_per_s: 0\n"));
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], "tires.sets.paper-table-II.rolling_standstill_speed_mm_per_s");
}

TEST(VehicleLoader, AllErrorsOfAFileAreReportedTogether) {
  std::string text = edited("  mass_kg: 3\n", "  mass_kg: -3\n");
  text = std::regex_replace(text, std::regex("gearbox_ratio: 10"), "gearbox_ratio: x");
  EXPECT_EQ(errorKeys(text).size(), 2u);
}

TEST(VehicleLoader, DynamicAboveStaticFrictionIsOnlyAWarning) {
  const vehicle::LoadedVehicle v = vehicle::parseVehicleSpec(edited("mu_dynamic: 0.75", "mu_dynamic: 1.2"), "v.yaml");
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_EQ(v.warnings[0].key, "tires.sets.paper-table-II.mu_dynamic");
}

TEST(VehicleLoader, UnknownTireSetThrowsNamingKnownOnes) {
  const vehicle::LoadedVehicle v = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml"));
  try {
    v.spec.tireSet("slick");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rubber-adams"), std::string::npos);
  }
}

TEST(VehicleLoader, HandlebarStemRangeIsCheckedNamingTheKey) {
  const std::string stem = "stem: \\{min_grip_above_axle_m: 0.85, max_grip_above_axle_m: 1.30\\}";
  const std::string k = "geometry.handlebar.stem.";
  EXPECT_EQ(errorKeys(edited(stem, "stem: {min_grip_above_axle_m: 1.3, max_grip_above_axle_m: 0.85}")),
            std::vector<std::string>{k + "max_grip_above_axle_m"});
  EXPECT_EQ(errorKeys(edited(stem, "stem: {min_grip_above_axle_m: -0.5, max_grip_above_axle_m: 1.3}")),
            std::vector<std::string>{k + "min_grip_above_axle_m"});
  EXPECT_EQ(errorKeys(edited(stem, "stem: {min_grip_above_axle_m: 0.85}")),
            std::vector<std::string>{k + "max_grip_above_axle_m"});
  EXPECT_EQ(errorKeys(edited(stem, "stem: {min_grip_above_axle_m: 1.2, max_grip_above_axle_m: 1.3}")),
            std::vector<std::string>{"geometry.handlebar.grip_above_axle_m"});
  const vehicle::VehicleSpec fixedColumn = vehicle::parseVehicleSpec(edited(" *" + stem + ".*\n", ""), "vehicle.yaml").spec;
  EXPECT_EQ(fixedColumn.geometry.gripAboveAxleMin, fixedColumn.geometry.gripAboveAxle);
  EXPECT_EQ(fixedColumn.geometry.gripAboveAxleMax, fixedColumn.geometry.gripAboveAxle);
  const vehicle::VehicleSpec shipped = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  EXPECT_DOUBLE_EQ(shipped.geometry.gripAboveAxleMin, 0.85);
  EXPECT_DOUBLE_EQ(shipped.geometry.gripAboveAxleMax, 1.30);
}

}  // namespace
}  // namespace ridersim

namespace ridersim {
namespace {

TEST(VehicleLoader, BrushTireSetReadsInSIAndRefusesThePapersFrictionKeys) {
  const vehicle::LoadedVehicle loaded = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml"));
  const vehicle::TireSpec& b = loaded.spec.tireSet("brush");  // a reference into `loaded`, kept alive
  EXPECT_EQ(b.model, vehicle::TireModel::Brush);
  EXPECT_DOUBLE_EQ(b.longitudinalRelaxation, 0.070);
  EXPECT_DOUBLE_EQ(b.lateralRelaxation, 0.140);
  EXPECT_DOUBLE_EQ(b.muDynamic, b.muStatic);
  // The default set is the paper's law.
  EXPECT_EQ(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.defaultTire().model,
            vehicle::TireModel::PaperFriction);
  // A transition speed has no meaning for a brush tire: named as an unknown key of that set.
  const std::vector<std::string> keys =
      errorKeys(edited("      model: brush\n", "      model: brush\n      v_mu_static_mm_per_s: 130\n"));
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], "tires.sets.brush.v_mu_static_mm_per_s");
  // A model that does not exist is named.
  const std::vector<std::string> unknown = errorKeys(edited("      model: brush\n", "      model: brushed\n"));
  EXPECT_NE(std::find(unknown.begin(), unknown.end(), "tires.sets.brush.model"), unknown.end());
}

TEST(VehicleLoader, EveryTireSetReadsHowItMeetsAGroundWhoseOverlapFallsApart) {
  const vehicle::LoadedVehicle loaded = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml"));
  for (const vehicle::TireSpec& t : loaded.spec.tireSets)
    EXPECT_EQ(t.contactParts, vehicle::ContactParts::Joined) << t.name << ": the shipped sets envelope";
  for (const std::string& set : {std::string("paper-table-II"), std::string("brush")}) {
    // A line inside the set, and the same line followed by the key.
    const std::string line = set == "brush" ? "      model: brush\n" : "    paper-table-II:\n";
    const vehicle::VehicleSpec spec =
        vehicle::parseVehicleSpec(edited(line, line + "      contact_parts: separate\n"), "vehicle.yaml").spec;
    EXPECT_EQ(spec.tireSet(set).contactParts, vehicle::ContactParts::Separate) << set;
  }
}

}  // namespace
}  // namespace ridersim
