#pragma once
// Where a run's gains come from, and its name in summary.json.

#include "core/named_enum.h"

namespace ridersim::sim {

/// Designed by pole placement on the planar model, or given by the scenario.
enum class GainSource { Design, Scenario };

}  // namespace ridersim::sim

namespace ridersim {

template <>
struct EnumNames<sim::GainSource> {
  static constexpr std::array<std::pair<sim::GainSource, std::string_view>, 2> table{{
      {sim::GainSource::Design, "design"},
      {sim::GainSource::Scenario, "scenario"},
  }};
};

}  // namespace ridersim

