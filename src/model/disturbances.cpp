#include "model/disturbances.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "model/payload.h"

namespace ridersim::model {

namespace {

SimTK::Vec3 vec(const std::array<double, 3>& a) { return SimTK::Vec3(a[0], a[1], a[2]); }

/// Where force `k` acts on its segment [m, segment frame].
SimTK::Vec3 stationOf(const ExternalForceSpec& f, const anthropometry::Segment& s) {
  if (f.pointName.empty()) return vec(f.point);
  if (f.pointName == "com") return s.com;
  try {
    return s.landmark(f.pointName);
  } catch (const std::out_of_range&) {
    std::string names;
    for (const anthropometry::Landmark& l : s.landmarks) names += ", " + l.name;
    throw InputError(f.key + ".point",
                     fmt::format("segment {} has no point '{}': expected com{}, or point_m: [x, y, z]", s.name(),
                                 f.pointName, names));
  }
}

std::vector<AppliedForce> appliedForces(const driver::DriverModel& driver, const anthropometry::SegmentSet& segments,
                                        const DisturbanceSpec& spec) {
  std::vector<AppliedForce> out;
  for (const ExternalForceSpec& f : spec.forces) {
    const anthropometry::Segment& s = segments.segments[segments.indexOf(f.segment.kind, f.segment.side)];
    AppliedForce a;
    a.kind = f.kind;
    a.pulse = f.pulse;
    a.body = driver.body(f.segment.kind, f.segment.side);
    a.station = stationOf(f, s);
    a.direction = f.direction;
    a.groundDirection = vec(f.groundDirection);
    out.push_back(a);
  }
  return out;
}

}  // namespace

BuiltDisturbances addDisturbances(Rig& rig, const driver::DriverModel* driver,
                                  const anthropometry::SegmentSet& segments, const DisturbanceSpec& spec) {
  BuiltDisturbances built;
  if (!spec.forces.empty() && driver) {
    auto* forces = new ExternalForces(rig.matter(), rig.forces(), rig.vehicle().chassis().getMobilizedBodyIndex(),
                                      appliedForces(*driver, segments, spec));
    SimTK::Force::Custom(rig.forces(), forces);
    built.forces = forces;
  }
  const vehicle::VehicleModel& v = rig.vehicle();
  const SimTK::Vec3 grips = 0.5 * (v.gripStation(Side::Left) + v.gripStation(Side::Right));
  for (const PayloadSpec& p : spec.payloads) {
    const SimTK::Vec3 at = vec(p.position);
    if (p.mount == PayloadMount::Segment && driver) {
      SimTK::MobilizedBody& body = rig.matter().updMobilizedBody(driver->body(p.segment.kind, p.segment.side));
      built.payloads.push_back(attachPayload(rig, body, at, p.mass, false));
    } else if (p.mount != PayloadMount::Segment) {
      const SimTK::Vec3 station = p.mount == PayloadMount::Handlebar ? grips + at : at;
      built.payloads.push_back(attachPayload(rig, rig.updVehicle().updChassis(), station, p.mass, true));
    }
    built.payloadMass += p.mass;
  }
  return built;
}

}  // namespace ridersim::model
