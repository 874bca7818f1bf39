#pragma once
// Where a run's gains come from, and its name in summary.json.

#include "core/named_enum.h"

namespace ridersim {

/// Designed by pole placement on the planar model, or given by the scenario.
enum class GainSource { Design, Scenario };

template <>
struct EnumNames<GainSource> {
  static constexpr std::array<std::pair<GainSource, std::string_view>, 2> table{{
      {GainSource::Design, "design"},
      {GainSource::Scenario, "scenario"},
  }};
};

}  // namespace ridersim
