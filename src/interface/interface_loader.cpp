#include "interface/interface_spec.h"

#include <cmath>

#include "core/yaml_reader.h"
#include "core/yaml_vec3.h"

namespace ridersim::interface {

namespace {

using yaml::Node;
using yaml::Range;

constexpr double kPercent = 0.01;

GripSpec readGrip(const Node& n) {
  n.onlyKeys({"stiffness_N_per_m", "damping_Ns_per_m", "torsional_stiffness_Nm_per_rad",
              "torsional_damping_Nms_per_rad", "max_force_N", "standing_load_percent_bw", "reference_subject"});
  GripSpec g;
  // Bounds: from a slack hand (10 N/m) to a rigid clamp (1e6 N/m); beyond, the step size of the
  // integrator would no longer resolve the hand's own vibration.
  g.stiffness = yaml::vec3(n, "stiffness_N_per_m", Range::closed(10, 1e5));
  g.damping = yaml::vec3(n, "damping_Ns_per_m", Range::closed(0, 1e3));
  g.torsionalStiffness = n.number("torsional_stiffness_Nm_per_rad", Range::closed(0, 1e3));
  g.torsionalDamping = n.number("torsional_damping_Nms_per_rad", Range::closed(0, 10));
  g.maxForce = n.number("max_force_N", Range::closed(1, 5000));
  return g;
}

DriverInterfaceSpec readInterface(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"grip", "feet"});
  DriverInterfaceSpec s;
  const Node grip = root.child("grip");
  s.grip = readGrip(grip);
  if (grip.has("reference_subject")) {
    const Node ref = grip.child("reference_subject");
    ref.onlyKeys({"body_mass_kg", "body_height_m"});
    s.gripReference = GripReferenceBuild{ref.number("body_mass_kg", Range::closed(20, 250)),
                                         ref.number("body_height_m", Range::closed(1.0, 2.5))};
  }
  const Node share = grip.child("standing_load_percent_bw");
  share.onlyKeys({"down", "forward"});
  s.standingHandLoadDown = share.number("down", Range::closed(0, 30), kPercent);
  s.standingHandLoadForward = share.number("forward", Range::closed(-10, 10), kPercent);
  const Node feet = root.child("feet");
  feet.onlyKeys({"friction_coefficient", "sole_width_of_foot_length"});
  s.feet.frictionCoefficient = feet.number("friction_coefficient", Range::closed(0.05, 2));
  s.feet.soleWidthOfLength = feet.number("sole_width_of_foot_length", Range::closed(0.2, 0.6));
  doc.finish();
  return s;
}

}  // namespace

DriverInterfaceSpec DriverInterfaceSpec::forSubject(double bodyMass, double bodyHeight) const {
  if (!gripReference) return *this;
  const double m = bodyMass / gripReference->bodyMass, h = bodyHeight / gripReference->bodyHeight;
  DriverInterfaceSpec out = *this;
  out.grip.stiffness *= m / h;
  out.grip.damping *= m / std::sqrt(h);
  out.grip.torsionalStiffness *= m * h;
  out.grip.torsionalDamping *= m * std::pow(h, 1.5);
  out.gripReference = GripReferenceBuild{bodyMass, bodyHeight};  // the values now hold for this subject
  return out;
}

DriverInterfaceSpec loadDriverInterface(const std::string& file) { return yaml::readFile(file, readInterface); }

DriverInterfaceSpec parseDriverInterface(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readInterface);
}

}  // namespace ridersim::interface
