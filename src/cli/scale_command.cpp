// ridersim scale: the 16-segment driver scaled to a subject, printed as a table, CSV or YAML.

#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "anthropometry/scaling.h"
#include "anthropometry/standing_posture.h"
#include "cli/commands.h"
#include "cli/print_diagnostics.h"
#include "core/paths.h"
#include "core/units.h"
#include "driver/reference_pose.h"
#include "model/handlebar_stem.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::cli {

namespace {

using anthropometry::Segment;
using anthropometry::SegmentSet;

struct ScaleOptions {
  double height = 0;
  double mass = 0;
  std::string sex{nameOf(anthropometry::Sex::Male)};
  std::string table = "winter";
  std::string format = "table";
  std::string units = "si";
  bool comparePaper = false;
  std::string vehicle = dataPath("bodies/vehicle.yaml");
  std::string posture = dataPath("bodies/driver-posture.yaml");
};

/// Unit conversion and labels for the output.
struct OutputUnits {
  bool paper = false;
  double length(double m) const { return paper ? m / units::kMillimetre : m; }
  double inertia(double kgm2) const { return paper ? kgm2 / units::kKgMm2 : kgm2; }
  const char* lengthUnit() const { return paper ? "mm" : "m"; }
  const char* inertiaUnit() const { return paper ? "kgmm2" : "kgm2"; }
};

/// The COMs printed: the table's own (Table III) where it has them, else the upright posture's.
std::vector<SimTK::Vec3> printedComs(const SegmentSet& set) {
  std::vector<SimTK::Vec3> com = anthropometry::uprightComs(set);
  for (std::size_t i = 0; i < com.size(); ++i)
    if (set.segments[i].tableCom) com[i] = *set.segments[i].tableCom;
  return com;
}

bool hasTableComs(const SegmentSet& set) { return set.segments.front().tableCom.has_value(); }

std::string num(double v) { return fmt::format("{:.6g}", v); }

void printCsv(const SegmentSet& set, const OutputUnits& u) {
  const std::string L = u.lengthUnit(), J = u.inertiaUnit();
  std::cout << fmt::format("segment,mass_kg,com_x_{0},com_y_{0},com_z_{0},Jx_{1},Jy_{1},Jz_{1},length_{0}\n",
                           L, J);
  const auto com = printedComs(set);
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const Segment& s = set.segments[i];
    std::cout << fmt::format("{},{},{},{},{},{},{},{},{}\n", s.name(), num(s.mass),
                             num(u.length(com[i][0])), num(u.length(com[i][1])),
                             num(u.length(com[i][2])), num(u.inertia(s.inertia[0])),
                             num(u.inertia(s.inertia[1])), num(u.inertia(s.inertia[2])),
                             num(u.length(s.length)));
  }
}

SimTK::Vec3 wholeBodyCom(const SegmentSet& set, const std::vector<SimTK::Vec3>& com) {
  SimTK::Vec3 sum(0);
  for (std::size_t i = 0; i < com.size(); ++i) sum += set.segments[i].mass * com[i];
  return sum / set.totalMass();
}

void printHeader(const SegmentSet& set) {
  std::cout << fmt::format("Segment set: table '{}' ({})\n", set.tableName, set.tableTitle);
  std::cout << fmt::format("Subject: {:g} m, {:g} kg, {}\n", set.subject.height, set.subject.mass,
                           anthropometry::sexName(set.subject.sex));
  std::cout << fmt::format("Raw segment mass sum {:.4f} kg, correction factor {:.6f}\n", set.rawMassSum,
                           set.massCorrection);
  for (const std::string& note : set.notes) std::cout << "Note: " << note << '\n';
  std::cout << (hasTableComs(set)
                    ? "COM: the table's own coordinates (Table III: reference posture on the vehicle, "
                      "y above the wheel axle)\n"
                    : "COM: upright standing posture, origin on the floor below the hip midpoint "
                      "(x forward, y up, z right)\n");
}

void printTable(const SegmentSet& set, const OutputUnits& u) {
  printHeader(set);
  const std::string L = u.lengthUnit(), J = u.paper ? "kg·mm²" : "kg·m²";
  std::cout << fmt::format("\n{:<11} {:>9} {:>10} {:>10} {:>10} {:>11} {:>11} {:>11} {:>9}\n", "segment",
                           "mass", "COM x", "COM y", "COM z", "Jx", "Jy", "Jz", "length");
  std::cout << fmt::format("{:<11} {:>9} {:>10} {:>10} {:>10} {:>11} {:>11} {:>11} {:>9}\n", "", "[kg]",
                           "[" + L + "]", "[" + L + "]", "[" + L + "]", "[" + J + "]", "[" + J + "]",
                           "[" + J + "]", "[" + L + "]");
  const auto com = printedComs(set);
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const Segment& s = set.segments[i];
    std::cout << fmt::format("{:<11} {:>9} {:>10} {:>10} {:>10} {:>11} {:>11} {:>11} {:>9}\n", s.name(),
                             num(s.mass), num(u.length(com[i][0])), num(u.length(com[i][1])),
                             num(u.length(com[i][2])), num(u.inertia(s.inertia[0])),
                             num(u.inertia(s.inertia[1])), num(u.inertia(s.inertia[2])),
                             num(u.length(s.length)));
  }
  const SimTK::Vec3 c = wholeBodyCom(set, com);
  std::cout << fmt::format("{:<11} {:>9} {:>10} {:>10} {:>10}\n", "whole body", num(set.totalMass()),
                           num(u.length(c[0])), num(u.length(c[1])), num(u.length(c[2])));
}

std::string yamlVec(const SimTK::Vec3& v, double scale) {
  return fmt::format("[{}, {}, {}]", num(v[0] * scale), num(v[1] * scale), num(v[2] * scale));
}

void printYaml(const SegmentSet& set, const OutputUnits& u) {
  const double ls = u.length(1.0), js = u.inertia(1.0);
  const std::string L = u.lengthUnit(), J = u.inertiaUnit();
  std::cout << fmt::format("table: {}\ntable_file: \"{}\"\n", set.tableName, set.tableFile);
  std::cout << fmt::format("subject: {{height_m: {}, mass_kg: {}, sex: {}}}\n", num(set.subject.height),
                           num(set.subject.mass), anthropometry::sexName(set.subject.sex));
  std::cout << fmt::format("raw_mass_sum_kg: {}\nmass_correction: {}\n", num(set.rawMassSum),
                           num(set.massCorrection));
  std::cout << "notes:" << (set.notes.empty() ? " []\n" : "\n");
  for (const std::string& n : set.notes) std::cout << "  - \"" << n << "\"\n";
  std::cout << fmt::format("com_posture: {}\nsegments:\n",
                           hasTableComs(set) ? "table" : "upright standing");
  const auto com = printedComs(set);
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const Segment& s = set.segments[i];
    std::cout << fmt::format("  {}:\n    mass_kg: {}\n    com_{}: {}\n    com_in_segment_{}: {}\n",
                             s.name(), num(s.mass), L, yamlVec(com[i], ls), L, yamlVec(s.com, ls));
    std::cout << fmt::format("    inertia_{}: {}\n    length_{}: {}\n", J, yamlVec(s.inertia, js), L,
                             num(s.length * ls));
    std::cout << fmt::format("    parent: {}\n    landmarks_{}:\n",
                             s.parent < 0 ? std::string("none") : set.segments[s.parent].name(), L);
    for (const anthropometry::Landmark& l : s.landmarks)
      std::cout << fmt::format("      {}: {}\n", l.name, yamlVec(l.position, ls));
  }
}

/// The segment COM heights of the reference posture on the vehicle beside Table III's.
void printPaperComparison(const SegmentSet& set, const ScaleOptions& o, const OutputUnits& u) {
  const vehicle::VehicleGeometry g = vehicle::loadVehicleSpec(o.vehicle).spec.geometry;
  const driver::DriverPosture posture = driver::loadDriverPosture(o.posture);
  // The driver stands with its COM over the axle (bodies/vehicle.yaml's reading of Table III), the
  // stem set for this subject and posture.
  const model::HandlebarSetting bar = model::fitHandlebar(g, set, posture);
  const SimTK::Transform& X_VS = bar.X_VS;
  const driver::ReferencePose& pose = bar.pose;
  const anthropometry::PaperTable paper = anthropometry::loadPaperTable(anthropometry::tableFile("paper"));
  std::cout << fmt::format("\nReference posture on the vehicle ({}, {}) beside Table III:\n"
                           "COM heights above the wheel axle [{}]; the driver's COM is over the axle\n\n",
                           o.posture, o.vehicle, u.lengthUnit());
  std::cout << fmt::format("{:<11} {:>10} {:>10} {:>8}\n", "segment", "model", "Table III", "diff");
  double paperMoment = 0, paperMass = 0;
  for (const anthropometry::PaperSegment& p : paper.segments) {
    paperMoment += p.mass * p.com[1];
    paperMass += p.mass;
  }
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const double height = (X_VS * pose.comOf(set, static_cast<int>(i)))[1];
    for (const anthropometry::PaperSegment& p : paper.segments)
      if (p.name == set.segments[i].name())
        std::cout << fmt::format("{:<11} {:>10.4g} {:>10.4g} {:>7.1f}%\n", p.name, u.length(height),
                                 u.length(p.com[1]), 100 * (height / p.com[1] - 1));
  }
  const double body = (X_VS * pose.wholeBodyCom)[1], tableBody = paperMoment / paperMass;
  std::cout << fmt::format("{:<11} {:>10.4g} {:>10.4g} {:>+8.3g} {}\n", "whole body", u.length(body),
                           u.length(tableBody), u.length(body - tableBody), u.lengthUnit());
  std::cout << fmt::format("Elbow flexion reaching the grips: {:.1f} deg\n",
                           pose.elbowFlexion[0] / units::kDegree);
  std::cout << fmt::format("Grip height (handlebar stem) above the axle: {:.4g} {}\n", u.length(bar.gripAboveAxle),
                           u.lengthUnit());
}

/// Runs `f`, renaming the keys of its errors that are about the subject rather than a file
/// ("sex", "table") to the options that set them ("--sex", "--table").
template <typename F>
auto asOptionErrors(F f) {
  try {
    return f();
  } catch (const InputError& e) {
    std::vector<Diagnostic> renamed = e.diagnostics();
    for (Diagnostic& d : renamed)
      if (d.file.empty() && !d.key.empty() && d.key.rfind("--", 0) != 0) d.key = "--" + d.key;
    throw InputError(renamed);
  }
}

}  // namespace

void addScaleCommand(CLI::App& app) {
  auto o = std::make_shared<ScaleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scale", "Scale the 16-segment driver to a subject and print its segments");
  cmd->footer("Example: ridersim scale --height 1.82 --mass 85 --sex male --table deleva");
  cmd->add_option("--height", o->height, "Stature [m] (not needed for --table paper)");
  cmd->add_option("--mass", o->mass, "Body mass [kg] (not needed for --table paper)");
  cmd->add_option("--sex", o->sex, joinNames(namesOf<anthropometry::Sex>(), " or ", ""))->capture_default_str();
  cmd->add_option("--table", o->table,
                  "Segment table: winter, zatsiorsky, deleva, paper, or a table file (.yaml)")
      ->capture_default_str();
  cmd->add_option("--format", o->format, "table, csv or yaml")
      ->check(CLI::IsMember({"table", "csv", "yaml"}))
      ->capture_default_str();
  cmd->add_option("--units", o->units, "si (m, kg, kg·m²) or paper (Table III's mm, kg, kg·mm²)")
      ->check(CLI::IsMember({"si", "paper"}))
      ->capture_default_str();
  cmd->add_flag("--compare-paper", o->comparePaper,
                "Also print the segment COM heights of the reference posture on the vehicle beside "
                "Table III's");
  cmd->add_option("--vehicle", o->vehicle, "Vehicle file, for --compare-paper")->capture_default_str();
  cmd->add_option("--posture", o->posture, "Posture file, for --compare-paper")->capture_default_str();
  cmd->callback([o] {
    anthropometry::Subject subject;
    subject.height = o->height;
    subject.mass = o->mass;
    subject.sex = anthropometry::parseSex(o->sex, "--sex");
    subject.table = o->table;
    const SegmentSet set = asOptionErrors([&] {
      const bool paper = anthropometry::tableFile(o->table) == anthropometry::tableFile("paper");
      if (!paper) anthropometry::checkSubject(subject, "--height", "--mass");
      return anthropometry::scale(subject);
    });
    printWarnings(set.warnings);
    const OutputUnits units{o->units == "paper"};
    if (o->format == "csv") printCsv(set, units);
    else if (o->format == "yaml") printYaml(set, units);
    else printTable(set, units);
    if (o->comparePaper) printPaperComparison(set, *o, units);
  });
}

}  // namespace ridersim::cli
