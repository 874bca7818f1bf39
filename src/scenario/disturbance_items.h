#pragma once
// The items of a scenario's `disturbances` list (core/field_one_of.h): a push, a gust or a payload,
// each declared here with its keys, units and ranges, filling the model's own spec
// (model/disturbance_spec.h), whose member initialisers are the defaults. The loader checks what
// relates the keys to one another, to the driver model and to the run's duration.

#include <optional>
#include <string>
#include <string_view>

#include "core/fields.h"
#include "core/units.h"
#include "core/yaml_reader.h"
#include "model/disturbance_spec.h"
#include "scenario/setting_views.h"

namespace ridersim::scenario {

/// Largest force of a push or gust [N]: a hard shove of a person is a few hundred newtons.
inline const yaml::Range kDisturbanceForce = yaml::Range::closed(0.1, 1e4);
/// A point on a segment, a payload's position [m]: within the vehicle's and a person's size.
inline const yaml::Range kBodyOffset = yaml::Range::closed(-3, 3);

/// A force spec of `kind`, with the spec's defaults.
inline model::ExternalForceSpec forceOfKind(model::ExternalForceKind kind) {
  model::ExternalForceSpec f;
  f.kind = kind;
  return f;
}

/// What a push and a gust share: the force, its start, where it acts and how the response is judged.
struct ForceKeys {
  model::ExternalForceSpec& force;
  std::string& segment;  ///< Table III's name, any case; empty: the spec's (the torso)
  double latestStart;    ///< [s] the run's duration

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"force_N", "the force"}.in("N").within(kDisturbanceForce).mustGive(), force.pulse.magnitude);
    v.number(Info{"start_s", "when it begins, before the run ends"}.in("s").within(Range::closed(0, latestStart)).mustGive(),
             force.pulse.start);
    v.text(Info{"segment", "the driver's segment it acts on (Table III's name, e.g. Torso, L_Thigh); none: Torso"},
           segment);
    v.text(Info{"point", "where on the segment: com or one of its landmarks (or point_m)"}, force.pointName);
    Vec3View at{force.point, kBodyOffset};
    v.custom(Info{"point_m", "where on the segment, in its frame (or point); none: point"}.in("m"), at);
    DirectionView towards{force.direction, force.groundDirection};
    v.custom(Info{"direction", "which way it pushes (the heading at its start, or in Ground); none: forward"},
             towards);
    v.number(Info{"settle_speed_m_per_s", "settled once |speed - set-point| stays below ..."}.in("m/s")
                 .within(Range::closed(0.001, 1)), force.settleSpeed);
    v.number(Info{"settle_pitch_deg", "... and |pitch - pitch at its start| below ..."}.in("deg", units::kDegree)
                 .within(Range::closed(0.01, 10)), force.settlePitch);
    v.number(Info{"settle_hold_s", "... for this long before the window ends"}.in("s").within(Range::closed(0, 60)),
             force.settleHold);
  }
};

/// A push: `force_N` for `duration_s` (its width at half force) with raised-cosine edges of `edge_s`,
/// so its impulse is force_N·duration_s (model/force_pulse.h).
struct PushItem {
  static constexpr std::string_view kKey = "push";
  model::ExternalForceSpec force = forceOfKind(model::ExternalForceKind::Push);
  std::string segment;
  double width = 0;          ///< [s]
  double latestStart = 3600; ///< [s] the run's duration (the reader's prototype sets it; the longest run's)

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.number(Info{"duration_s", "its width at half force"}.in("s").within(yaml::Range::closed(0.002, 60)).mustGive(),
             width);
    v.number(Info{"edge_s", "raised-cosine edges, at most duration_s"}.in("s").within(yaml::Range::closed(0.001, 10)),
             force.pulse.rise);
    ForceKeys common{force, segment, latestStart};
    common.fields(v);
  }
};

/// A gust: `force_N` reached over `rise_s`, held for `hold_s`, gone over `fall_s` (a wind force,
/// ½·rho·v²·C_d·A: src/model/README.md, "Disturbances").
struct GustItem {
  static constexpr std::string_view kKey = "gust";
  model::ExternalForceSpec force = forceOfKind(model::ExternalForceKind::Gust);
  std::string segment;
  double latestStart = 3600; ///< [s] the run's duration (the reader's prototype sets it; the longest run's)

  template <class V>
  void fields(V& v) {
    using fields::Info;
    const yaml::Range edge = yaml::Range::closed(0.001, 3600);
    v.number(Info{"rise_s", "reaches force_N over ..."}.in("s").within(edge).mustGive(), force.pulse.rise);
    v.number(Info{"hold_s", "holds it ..."}.in("s").within(yaml::Range::closed(0, 3600)).mustGive(), force.pulse.hold);
    v.number(Info{"fall_s", "and is gone over ..."}.in("s").within(edge).mustGive(), force.pulse.fall);
    ForceKeys common{force, segment, latestStart};
    common.fields(v);
  }
};

/// A payload: `mass_kg` at `position_m` on the chassis, the handlebar (from the grips' midpoint) or a
/// segment of the driver (a backpack: Torso).
struct PayloadItem {
  static constexpr std::string_view kKey = "payload";
  model::PayloadSpec payload;
  std::string attachedTo;  ///< chassis, handlebar or a segment's name (any case)

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.number(Info{"mass_kg", "its mass"}.in("kg").within(yaml::Range::closed(0.01, 200)).mustGive(), payload.mass);
    v.text(Info{"attached_to", "chassis, handlebar or a segment of the driver (Table III's name)"}.mustGive(),
           attachedTo);
    Vec3View at{payload.position, kBodyOffset};
    v.custom(Info{"position_m", "where: chassis frame; handlebar: from the grips' midpoint; segment: its frame; none: [0, 0, 0]"}
                 .in("m"), at);
  }
};

}  // namespace ridersim::scenario
