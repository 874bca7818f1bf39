// ridersim._ridersim.scale, design and population: the segment table of a subject, the balance
// controller's design, and riders drawn from a population model, as `ridersim scale`, `ridersim design`
// and a study's population compute them.

#include <cstdint>
#include <optional>

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "anthropometry/scaling.h"
#include "anthropometry/standing_posture.h"
#include "control/controller_design.h"
#include "control/planar_model.h"
#include "control/pole_placement.h"
#include "core/paths.h"
#include "python/bindings.h"
#include "study/population.h"
#include "vehicle/vehicle_loader.h"

namespace py = pybind11;

namespace ridersim::python {

namespace {

std::vector<double> vec(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

/// One dict per segment: its mass, its COM in its own frame and in the upright standing posture (or
/// the table's own, Table III, as `ridersim scale` prints them), its principal inertias and length.
py::dict scale(double height, double mass, const std::string& sex, const std::string& table) {
  anthropometry::Subject subject;
  subject.height = height;
  subject.mass = mass;
  subject.sex = anthropometry::parseSex(sex, "sex");
  subject.table = table;
  if (anthropometry::tableFile(table) != anthropometry::tableFile("paper"))
    anthropometry::checkSubject(subject, "height_m", "mass_kg");
  const anthropometry::SegmentSet set = anthropometry::scale(subject);
  const std::vector<SimTK::Vec3> upright = anthropometry::uprightComs(set);
  py::list segments;
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const anthropometry::Segment& s = set.segments[i];
    py::dict d;
    d["segment"] = s.name();
    d["mass_kg"] = s.mass;
    d["com_m"] = vec(s.tableCom ? *s.tableCom : upright[i]);
    d["com_in_segment_m"] = vec(s.com);
    d["inertia_kgm2"] = vec(s.inertia);
    d["length_m"] = s.length;
    d["parent"] = s.parent < 0 ? std::string() : set.segments[s.parent].name();
    segments.append(d);
  }
  py::list warnings;
  for (const Diagnostic& w : set.warnings) warnings.append(w.format());
  py::dict out;
  out["segments"] = segments;
  out["table"] = set.tableName;
  out["table_title"] = set.tableTitle;
  out["com_posture"] = set.segments.front().tableCom ? "table" : "upright standing";
  out["mass_correction"] = set.massCorrection;
  out["notes"] = set.notes;
  out["warnings"] = warnings;
  return out;
}

py::dict design(const std::optional<std::string>& vehicleFile, const std::optional<std::string>& poles,
                bool includeRotorInertia) {
  const vehicle::LoadedVehicle vehicle = vehicle::loadVehicleSpec(vehicleFile.value_or(dataPath("bodies/vehicle.yaml")));
  std::vector<control::Pole> requested = control::paperPoles();
  if (poles) {
    requested = control::parsePoles(*poles, "poles");
    control::validatePoles(requested, "poles");
  }
  control::PlanarLumping lumping;
  lumping.includeRotorInertia = includeRotorInertia;
  const control::ControllerDesign d =
      control::designController(control::planarParametersFrom(vehicle.spec, lumping), requested, "poles");
  py::list modes;
  for (const control::ClosedLoopMode& m : d.modes)
    modes.append(py::dict(py::arg("eigenvalue") = m.eigenvalue, py::arg("natural_frequency_rad_s") = m.naturalFrequency,
                          py::arg("damping_ratio") = m.dampingRatio, py::arg("theta_over_phi") = m.thetaOverPhi));
  py::list stiffness;
  for (const control::StiffnessMode& m : d.stiffnessModes)
    stiffness.append(py::dict(py::arg("frequency_rad_s") = m.frequency, py::arg("shape_theta") = m.shapeTheta));
  const control::PlanarParameters& p = d.parameters;
  py::dict out;
  out["gains"] = std::vector<double>{d.gains(0), d.gains(1), d.gains(2), d.gains(3)};
  out["open_loop_eigenvalues"] = d.openLoopEigenvalues;
  out["controllable"] = d.controllability.controllable;
  out["controllability_condition_number"] = d.controllability.conditionNumber;
  out["requested_poles"] = d.requestedPoles;
  out["closed_loop_eigenvalues"] = d.closedLoopEigenvalues;
  out["modes"] = modes;
  out["mode_shapes"] = stiffness;
  out["planar_model"] = py::dict(py::arg("body_mass_kg") = p.bodyMass, py::arg("body_inertia_kgm2") = p.bodyInertia,
                                 py::arg("com_height_m") = p.comHeight, py::arg("wheel_mass_kg") = p.wheelMass,
                                 py::arg("wheel_inertia_kgm2") = p.wheelInertia, py::arg("wheel_radius_m") = p.wheelRadius,
                                 py::arg("gravity_m_s2") = p.gravity);
  return out;
}

/// `count` riders, round(count·male_share) men then the women, as a study's population draws them.
py::dict population(const std::string& file, int count, std::uint64_t seed, double maleShare) {
  const study::Population model = study::loadPopulation(file);
  study::DrawRequest request;
  request.count = count;
  request.seed = seed;
  request.maleShare = maleShare;
  const study::DrawResult drawn = study::drawSubjects(model, request);
  std::vector<std::string> sexes;
  std::vector<double> heights, masses;
  for (const study::SampledSubject& s : drawn.subjects) {
    sexes.emplace_back(anthropometry::sexName(s.sex));
    heights.push_back(s.height);
    masses.push_back(s.mass);
  }
  py::dict out;
  out["sex"] = sexes;
  out["height_m"] = heights;
  out["mass_kg"] = masses;
  out["rejected"] = drawn.rejected;
  return out;
}

}  // namespace

void bindTools(py::module_& m) {
  m.def("scale", &scale, py::arg("height_m"), py::arg("mass_kg"), py::arg("sex"), py::arg("table"),
        "The 16 segments scaled to a subject (as `ridersim scale`): a dict with `segments` (one dict each).");
  m.def("design", &design, py::arg("vehicle"), py::arg("poles"), py::arg("include_rotor_inertia"),
        "The balance controller designed on the vehicle's planar model (as `ridersim design`).");
  m.def("population", &population, py::arg("file"), py::arg("count"), py::arg("seed"), py::arg("male_share"),
        "Riders drawn from a population model (bodies/population/*.yaml): sex, height_m, mass_kg, rejected.");
  m.def("data_path", &dataPath, py::arg("relative"), "A file in ridersim's data folder (bodies/, motions/, scenarios/).");
}

}  // namespace ridersim::python
