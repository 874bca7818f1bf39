#pragma once
// A published segment table (bodies/anthropometry/<name>.yaml) as data: its rows as published and
// how our segments are made from them.
//
// Two kinds of table:
//  - proportional (Winter, de Leva): mass = fraction x body mass, radius of gyration = fraction x
//    row length, so every mass is proportional to body mass and every inertia to mass x height²;
//  - regression (Zatsiorsky-Seluyanov): mass [kg] and moments of inertia [kg·cm²] are
//    B0 + B1·M[kg] + B2·H[cm].
// Every row gives its length as a fraction of stature (lengths in mm at a reference stature are
// converted when loading), its COM as a fraction of the length from one end, and either its mass
// fraction and radii or its regressions.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "anthropometry/subject.h"
#include "core/simbody.h"

namespace ridersim::anthropometry {

enum class TableKind { Proportional, Regression };

/// B0 + B1·mass[kg] + B2·height[cm].
struct Regression {
  double b0 = 0, b1 = 0, b2 = 0;
  double at(double massKg, double heightCm) const { return b0 + b1 * massKg + b2 * heightCm; }
};

/// One published row (one body part between two landmarks).
struct TableRow {
  std::string name;
  /// Row length per stature. For a foot row: the foot length (heel to toe tip); its COM and radii
  /// then refer to the line between the two `axis` landmarks (skeleton.yaml).
  double lengthOfStature = 0;
  bool isFoot = false;
  std::array<std::string, 2> axis;  ///< foot rows: landmark names, e.g. {"ankle", "metatarsal_head"}
  double comFraction = 0;           ///< COM position per row (axis) length
  bool comFromProximal = true;      ///< measured from the row's proximal (foot: first) end

  // Proportional rows
  double massFraction = 0;
  SimTK::Vec3 radii;                ///< radii of gyration about x, y, z per row (axis) length

  // Regression rows
  Regression mass;                  ///< [kg]
  std::array<Regression, 3> inertia;  ///< about x, y, z [kg·cm²]
};

/// One row evaluated for one subject, about the row's own COM.
struct RowValues {
  double mass = 0;            ///< [kg]
  double length = 0;          ///< [m] row length (axis length for foot rows)
  double comFromStart = 0;    ///< [m] from the row's proximal end (foot: first landmark)
  SimTK::Vec3 inertia;        ///< principal moments about x, y, z [kg·m²]
};

/// The key of the rows that serve every sex the table applies to (beside one key per sex).
inline constexpr const char* kAnySex = "any";

/// The rows for one sex (or for both, key kAnySex).
struct TableVariant {
  TableKind kind = TableKind::Proportional;
  double sampleHeight = 0;  ///< [m] the sample's mean stature, 0 if not given
  double sampleMass = 0;    ///< [kg] the sample's mean mass, 0 if not given
  std::map<std::string, TableRow> rows;
  /// Our segment kinds ("head_neck", "torso", "pelvis", "upper_arm", "forearm", "hand", "thigh",
  /// "calf", "foot") -> the rows that make them, proximal to distal.
  std::map<std::string, std::vector<std::string>> composition;

  /// `row` for a subject of `massKg` and `heightM`; `axisLength` [m] is the length COM and radii
  /// refer to (the row length except for foot rows).
  RowValues evaluate(const TableRow& row, double massKg, double heightM, double axisLength) const;
};

/// Who a table was measured on and the range it is meant for.
struct Population {
  std::string description;
  std::vector<Sex> sexes;
  double heightMin = 0, heightMax = 0;  ///< [m]
  double massMin = 0, massMax = 0;      ///< [kg]
  double bmiMin = 0, bmiMax = 0;        ///< [kg/m²]
};

struct SegmentTable {
  std::string name;
  std::string title;
  std::string file;
  Population population;
  std::map<std::string, TableVariant> variants;  ///< nameOf(sex) or kAnySex

  /// The variant for `sex`; throws InputError if the table has none for it.
  const TableVariant& variantFor(Sex sex) const;
};

/// The segment kinds a table must compose (see TableVariant::composition).
const std::vector<std::string>& composedSegmentKeys();

/// Reads a table file (format: segment-table); throws InputError listing every problem.
SegmentTable loadSegmentTable(const std::string& file);
SegmentTable parseSegmentTable(const std::string& text, const std::string& name);

}  // namespace ridersim::anthropometry
