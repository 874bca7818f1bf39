#include "anthropometry/segment_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/units.h"
#include "core/yaml_vec3.h"

namespace ridersim::anthropometry {

namespace {

using yaml::Node;
using yaml::Range;

const std::vector<std::string> kFootLandmarks = {"ankle", "heel", "toe", "metatarsal_head"};

Regression readRegression(const Node& n, const std::string& key) {
  const std::vector<double> b = n.numbers(key, Range::closed(-1e5, 1e5));
  if (b.size() != 3) {
    if (n.has(key) && n.child(key).isSequence())
      n.errorAt(key, "expected three coefficients [B0, B1 per kg, B2 per cm]");
    return {};
  }
  return {b[0], b[1], b[2]};
}

/// The row length per stature: `<prefix>_of_stature`, or `<prefix>_mm` at the reference stature.
double readLength(const Node& n, const std::string& prefix, double referenceStatureMm) {
  const std::string ofStature = prefix + "_of_stature", inMm = prefix + "_mm";
  const bool hasFraction = n.has(ofStature), hasMm = n.has(inMm);
  if (hasFraction == hasMm) {
    n.error(fmt::format("give exactly one of '{}' and '{}'", ofStature, inMm));
    return SimTK::NaN;
  }
  if (hasFraction) return n.number(ofStature, Range::closed(0.0, 1.0));
  if (!(referenceStatureMm > 0)) {
    n.errorAt(inMm, "a length in mm needs the variant's reference_stature_mm");
    return SimTK::NaN;
  }
  return n.number(inMm, Range::closed(1, 3000)) / referenceStatureMm;
}

TableRow readRow(const Node& n, const std::string& name, TableKind kind, double referenceStatureMm) {
  n.onlyKeys({"mass_fraction", "length_of_stature", "length_mm", "foot_length_of_stature",
              "foot_length_mm", "axis", "com_fraction", "com_from", "radii_of_length", "mass_kg",
              "inertia_kgcm2"});
  TableRow r;
  r.name = name;
  r.isFoot = n.has("axis");
  if (r.isFoot) {
    r.lengthOfStature = readLength(n, "foot_length", referenceStatureMm);
    const Node axis = n.child("axis");
    if (!axis.isSequence() || axis.size() != 2) {
      axis.error("expected two foot landmarks, e.g. [ankle, metatarsal_head]");
    } else {
      for (std::size_t i = 0; i < 2; ++i) {
        r.axis[i] = axis.element(i).asText();
        if (std::find(kFootLandmarks.begin(), kFootLandmarks.end(), r.axis[i]) == kFootLandmarks.end())
          axis.element(i).error(fmt::format("'{}' is not a foot landmark (ankle, heel, toe, "
                                            "metatarsal_head)", r.axis[i]));
      }
    }
    r.comFromProximal = n.choice("com_from", {"first", "second"}) != "second";
  } else {
    r.lengthOfStature = readLength(n, "length", referenceStatureMm);
    r.comFromProximal = n.choice("com_from", {"proximal", "distal"}) != "distal";
  }
  r.comFraction = n.number("com_fraction", Range::closed(0.0, 1.0));

  if (kind == TableKind::Proportional) {
    r.massFraction = n.number("mass_fraction", Range::closed(0.0, 1.0));
    r.radii = yaml::vec3(n, "radii_of_length", Range::closed(0.001, 5));
  } else {
    r.mass = readRegression(n, "mass_kg");
    const Node inertia = n.child("inertia_kgcm2");
    inertia.onlyKeys({"x", "y", "z"});
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) r.inertia[i] = readRegression(inertia, axes[i]);
  }
  return r;
}

TableVariant readVariant(const Node& n) {
  n.onlyKeys({"kind", "reference_stature_mm", "sample_mass_kg", "rows", "segments"});
  TableVariant v;
  v.kind = n.choice("kind", {"proportional", "regression"}) == "regression" ? TableKind::Regression
                                                                            : TableKind::Proportional;
  const double referenceMm = n.numberOr("reference_stature_mm", 0.0, Range::closed(500, 2750));
  v.sampleHeight = referenceMm * units::kMillimetre;
  v.sampleMass = n.numberOr("sample_mass_kg", 0.0, Range::closed(10, 400));

  const Node rows = n.child("rows");
  for (const std::string& name : rows.keys())
    v.rows[name] = readRow(rows.child(name), name, v.kind, referenceMm);

  const Node segments = n.child("segments");
  segments.onlyKeys(composedSegmentKeys());
  for (const std::string& key : composedSegmentKeys()) {
    const Node parts = segments.child(key);
    if (!parts.valid()) continue;
    if (!parts.isSequence() || parts.size() == 0) {
      parts.error("expected a list of row names, proximal to distal");
      continue;
    }
    std::vector<std::string>& names = v.composition[key];
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string row = parts.element(i).asText();
      if (!v.rows.count(row)) {
        std::vector<std::string> known;
        for (const auto& entry : v.rows) known.push_back(entry.first);
        const std::string close = yaml::closestMatch(row, known);
        parts.element(i).error(fmt::format("no row named '{}' under rows{}", row,
                                           close.empty() ? "" : "; did you mean '" + close + "'?"));
      } else if (v.rows.at(row).isFoot != (key == "foot")) {
        parts.element(i).error(key == "foot" ? "the foot needs a foot row (with an 'axis')"
                                             : "a foot row (with an 'axis') can only make the foot");
      }
      names.push_back(row);
    }
  }
  return v;
}

Population readPopulation(const Node& n) {
  n.onlyKeys({"description", "sexes", "plausible_height_m", "plausible_mass_kg", "plausible_bmi"});
  Population p;
  p.description = n.text("description");
  const Node sexes = n.child("sexes");
  for (std::size_t i = 0; i < sexes.size(); ++i) {
    const std::string s = sexes.element(i).asText();
    if (const std::optional<Sex> sex = parseName<Sex>(s)) p.sexes.push_back(*sex);
    else sexes.element(i).error(fmt::format("'{}' is not {}", s, joinNames(namesOf<Sex>())));
  }
  if (p.sexes.empty()) sexes.error("expected a list of the sexes the table applies to");
  auto range = [&](const std::string& key, const Range& bounds, double& lo, double& hi) {
    const std::vector<double> v = n.numbers(key, bounds);
    if (v.size() == 2 && v[0] < v[1]) {
      lo = v[0];
      hi = v[1];
    } else if (n.has(key)) {
      n.errorAt(key, "expected [lowest, highest] with lowest < highest");
    }
  };
  range("plausible_height_m", Range::closed(0.5, 2.75), p.heightMin, p.heightMax);
  range("plausible_mass_kg", Range::closed(10, 400), p.massMin, p.massMax);
  range("plausible_bmi", Range::closed(5, 100), p.bmiMin, p.bmiMax);
  return p;
}

SegmentTable readTable(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"name", "format", "title", "population", "composition", "variants"});
  SegmentTable t;
  t.file = doc.file();
  t.name = root.text("name");
  root.choice("format", {"segment-table"});
  t.title = root.text("title");
  t.population = readPopulation(root.child("population"));
  const Node variants = root.child("variants");
  std::vector<std::string> variantKeys = namesOf<Sex>();
  variantKeys.push_back(kAnySex);
  variants.onlyKeys(variantKeys);
  for (const std::string& key : variants.keys()) t.variants[key] = readVariant(variants.child(key));
  if (variants.valid() && t.variants.empty()) variants.error("expected " + joinNames(variantKeys));
  doc.finish();
  return t;
}

}  // namespace

const std::vector<std::string>& composedSegmentKeys() {
  static const std::vector<std::string> keys = {"head_neck", "torso", "pelvis", "upper_arm",
                                                "forearm",   "hand",  "thigh",  "calf", "foot"};
  return keys;
}

RowValues TableVariant::evaluate(const TableRow& row, double massKg, double heightM,
                                 double axisLength) const {
  RowValues v;
  v.length = axisLength;
  v.comFromStart = (row.comFromProximal ? row.comFraction : 1.0 - row.comFraction) * axisLength;
  if (kind == TableKind::Proportional) {
    v.mass = row.massFraction * massKg;
    for (int i = 0; i < 3; ++i) v.inertia[i] = v.mass * SimTK::square(row.radii[i] * axisLength);
  } else {
    const double heightCm = heightM / units::kCentimetre;
    v.mass = row.mass.at(massKg, heightCm);
    for (int i = 0; i < 3; ++i) v.inertia[i] = row.inertia[i].at(massKg, heightCm) * units::kKgCm2;
  }
  return v;
}

const TableVariant& SegmentTable::variantFor(Sex sex) const {
  const bool applies = std::find(population.sexes.begin(), population.sexes.end(), sex) !=
                       population.sexes.end();
  const auto exact = variants.find(sexName(sex));
  if (applies && exact != variants.end()) return exact->second;
  const auto any = variants.find(kAnySex);
  if (applies && any != variants.end()) return any->second;
  throw InputError("sex", fmt::format("table '{}' ({}) has no data for {} subjects: {}", name, file,
                                      sexName(sex), population.description));
}

SegmentTable loadSegmentTable(const std::string& file) {
  return yaml::readFile(file, readTable);
}

SegmentTable parseSegmentTable(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readTable);
}

}  // namespace ridersim::anthropometry
