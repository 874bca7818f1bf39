#include "model/body_names.h"

#include <fmt/format.h>

namespace ridersim::model {

std::vector<std::string> bodyNames(const Rig& rig, const AttachedDriver& driver,
                                   const std::vector<SimTK::MobilizedBodyIndex>& payloads) {
  const SimTK::SimbodyMatterSubsystem& matter = rig.matter();
  std::vector<std::string> names(static_cast<std::size_t>(matter.getNumBodies()));
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = fmt::format("body_{}", i);
  const auto name = [&](SimTK::MobilizedBodyIndex ix, std::string text) {
    names[static_cast<std::size_t>(static_cast<int>(ix))] = std::move(text);
  };
  name(SimTK::GroundIndex, "ground");
  const vehicle::VehicleModel& v = rig.vehicle();
  name(v.chassis().getMobilizedBodyIndex(), "chassis");
  for (Side side : kBothSides) {
    name(v.wheel(side).getMobilizedBodyIndex(), "wheel_" + sideName(side));
    if (v.hasRotorBodies()) name(v.rotor(side).getMobilizedBodyIndex(), "rotor_" + sideName(side));
  }
  for (const NamedBody& b : driver.bodies()) name(b.body, b.name);
  for (std::size_t k = 0; k < payloads.size(); ++k) name(payloads[k], fmt::format("payload_{}", k + 1));
  return names;
}

std::vector<std::string> coordinateNames(const Rig& rig, const std::vector<std::string>& bodies,
                                         const SimTK::State& state) {
  const SimTK::SimbodyMatterSubsystem& matter = rig.matter();
  std::vector<std::string> names(static_cast<std::size_t>(state.getNQ()));
  for (SimTK::MobilizedBodyIndex ix(1); ix < matter.getNumBodies(); ++ix) {
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(ix);
    const std::string& body = bodies[static_cast<std::size_t>(static_cast<int>(ix))];
    const int first = mobod.getFirstQIndex(state), n = mobod.getNumQ(state);
    std::vector<std::string> own;
    if (SimTK::MobilizedBody::Pin::isInstanceOf(mobod) && n == 1) {
      own = {"angle_rad"};
    } else if ((SimTK::MobilizedBody::Ball::isInstanceOf(mobod) && n == 4) ||
               (SimTK::MobilizedBody::Free::isInstanceOf(mobod) && n == 7)) {
      own = {"qw", "qx", "qy", "qz"};
      if (n == 7) own.insert(own.end(), {"x_m", "y_m", "z_m"});
    } else {
      for (int k = 0; k < n; ++k) own.push_back(fmt::format("q{}", k));
    }
    for (int k = 0; k < n; ++k) names[static_cast<std::size_t>(first + k)] = body + "_" + own[static_cast<std::size_t>(k)];
  }
  return names;
}

}  // namespace ridersim::model
