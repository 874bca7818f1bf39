#include "anthropometry/paper_table.h"

#include <set>

#include <fmt/format.h>

#include "anthropometry/segment.h"
#include "anthropometry/segment_set.h"
#include "core/units.h"
#include "core/yaml_vec3.h"

namespace ridersim::anthropometry {

namespace {

using yaml::Node;
using yaml::Range;

PaperTable readPaper(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"name", "title", "format", "geometry", "segments"});
  PaperTable t;
  t.file = doc.file();
  t.name = root.text("name");
  t.title = root.text("title");
  root.choice("format", {"fixed-segments"});
  const Node geometry = root.child("geometry");
  geometry.onlyKeys({"table", "stature_m"});
  t.geometryTable = geometry.text("table");
  t.stature = geometry.number("stature_m", Range::closed(0.5, 2.5));

  std::vector<std::string> expected;
  for (const auto& [kind, side] : segmentOrder()) expected.push_back(segmentName(kind, side));
  const Node segments = root.child("segments");
  segments.onlyKeys(expected);
  for (const std::string& name : expected) {
    const Node s = segments.child(name);
    if (!s.valid()) continue;
    s.onlyKeys({"com_mm", "mass_kg", "inertia_kgmm2"});
    PaperSegment p;
    p.name = name;
    p.com = yaml::vec3(s, "com_mm", Range::closed(-3000, 3000), units::kMillimetre);
    p.mass = s.number("mass_kg", Range::closed(0.01, 300));
    p.inertia = yaml::vec3(s, "inertia_kgmm2", Range::closed(1e-3, 1e9), units::kKgMm2);
    t.segments.push_back(p);
  }
  doc.finish();
  return t;
}

}  // namespace

PaperTable loadPaperTable(const std::string& file) {
  return yaml::readFile(file, readPaper);
}

PaperTable parsePaperTable(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readPaper);
}

}  // namespace ridersim::anthropometry
