#pragma once
// The segments of a reference profile in a scenario file (`setpoint.speed`, `setpoint.yaw_rate`): a
// list of hold, ramp, step and table items (core/field_one_of.h), each declared here with its keys,
// units and ranges. A speed profile's keys are in m/s, a yaw rate's in deg/s, so each segment is a
// template on the quantity. The loader builds the ReferenceProfile (control/reference_profile.h) from
// them and checks what relates their keys to one another.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/fields.h"
#include "core/units.h"
#include "core/yaml_reader.h"

namespace ridersim::scenario {

/// Which reference profile a list of segments gives: its keys' units.
enum class ProfileQuantity { Speed, YawRate };

/// Units of one kind of reference profile, as they appear in its keys.
struct ProfileUnits {
  std::string value;     ///< key suffix of a value, e.g. "m_per_s"
  std::string rate;      ///< key suffix of a rate of change, e.g. "m_per_s2"
  std::string table;     ///< key of a table's values, e.g. "speed_m_per_s"
  std::string unit;      ///< the value's unit as the reference writes it, e.g. "m/s"
  std::string rateUnit;  ///< e.g. "m/s²"
  double toSI;           ///< value unit -> SI
  double limit;          ///< largest |value| accepted, in file units
  double rateLimit;      ///< largest rate of change accepted, in file units (a step is the way to jump)
};

inline const ProfileUnits& profileUnits(ProfileQuantity q) {
  static const ProfileUnits speed{"m_per_s", "m_per_s2", "speed_m_per_s", "m/s", "m/s²", 1.0, 10.0, 100.0};
  static const ProfileUnits yaw{"deg_per_s", "deg_per_s2", "yaw_rate_deg_per_s", "deg/s", "deg/s²",
                                units::kDegree, 360.0, 10000.0};
  return q == ProfileQuantity::Speed ? speed : yaw;
}

/// A segment's duration [s]: from a millisecond (the controller's period) to an hour (the longest run).
inline const yaml::Range kSegmentDuration = yaml::Range::closed(1e-3, 3600);
/// Table times [s]: within the longest run.
inline const yaml::Range kTableTime = yaml::Range::closed(0, 3600);

/// A value of the profile's quantity, as a key `prefix` + its unit suffix spells it.
inline fields::Info profileValue(ProfileQuantity q, const std::string& key, const std::string& meaning) {
  const ProfileUnits& u = profileUnits(q);
  return fields::Info{key, meaning}.in(u.unit, u.toSI).within(yaml::Range::closed(-u.limit, u.limit));
}

/// Holds the value reached so far.
template <ProfileQuantity Q>
struct HoldSegment {
  static constexpr std::string_view kKey = "hold";
  double duration = 0;  ///< [s]

  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"duration_s", "holds the value this long"}.in("s").within(kSegmentDuration).mustGive(),
             duration);
  }
};

/// Ramps linearly to a value, at a rate or over a duration (exactly one of the two: the loader's check).
template <ProfileQuantity Q>
struct RampSegment {
  static constexpr std::string_view kKey = "ramp";
  double target = 0;             ///< [SI]
  std::optional<double> rate;    ///< [SI per s]
  std::optional<double> duration;  ///< [s]

  template <class V>
  void fields(V& v) {
    const ProfileUnits& u = profileUnits(Q);
    v.number(profileValue(Q, "to_" + u.value, "ramps to this value").mustGive(), target);
    v.optionalNumber(fields::Info{"rate_" + u.rate, "... at this rate (or over duration_s)"}
                         .in(u.rateUnit, u.toSI).within(yaml::Range::closed(1e-3, u.rateLimit)), rate);
    v.optionalNumber(fields::Info{"duration_s", "... over this time (or at rate_...)"}.in("s")
                         .within(kSegmentDuration), duration);
  }
};

/// Jumps to a value.
template <ProfileQuantity Q>
struct StepSegment {
  static constexpr std::string_view kKey = "step";
  double target = 0;  ///< [SI]

  template <class V>
  void fields(V& v) {
    v.number(profileValue(Q, "to_" + profileUnits(Q).value, "jumps to this value").mustGive(), target);
  }
};

/// Values at times from the segment's start, linearly interpolated.
template <ProfileQuantity Q>
struct TableSegment {
  static constexpr std::string_view kKey = "table";
  std::vector<double> times;   ///< [s], from 0, increasing (the loader's check)
  std::vector<double> values;  ///< [SI], as many as times

  template <class V>
  void fields(V& v) {
    const ProfileUnits& u = profileUnits(Q);
    v.numbers(fields::Info{"time_s", "times from the start of the table, from 0, increasing"}.in("s")
                  .within(kTableTime).mustGive(), times);
    v.numbers(profileValue(Q, u.table, "the values at those times").mustGive(), values);
  }
};

}  // namespace ridersim::scenario
