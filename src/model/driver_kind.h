#pragma once
// The driver models a scenario can put on the vehicle (driver.model), and their names there and in
// summary.json. Apart from attached_driver.h so that a scenario names one without Simbody.

#include "core/named_enum.h"

namespace ridersim::model {

enum class DriverKind {
  Segmented,  ///< the 16 segments with their joints, hands and feet tied to the vehicle (segmented_driver.h)
  Rigid,      ///< the segments welded together onto the chassis (rigid_driver.h)
};

}  // namespace ridersim::model

namespace ridersim {

template <>
struct EnumNames<model::DriverKind> {
  static constexpr std::array<std::pair<model::DriverKind, std::string_view>, 2> table{
      {{model::DriverKind::Segmented, "segmented"}, {model::DriverKind::Rigid, "rigid"}}};
};

}  // namespace ridersim

