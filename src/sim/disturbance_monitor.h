#pragma once
// DisturbanceMonitor: how the vehicle answers each push or gust (model/external_forces.h), at the
// controller's samples, from the ground truth, for summary.json's `disturbances`.
//
// Each force's response window runs from its start to the next force's start (or the end of the run).
// Everything is measured from the sample at the start, relative to what the set-point asks, so that
// the same numbers mean the same at standstill and at speed:
//  - pitch change: chassis pitch minus its value at the start;
//  - speed change: (speed - speed set-point) minus its value at the start;
//  - offset: the distance moved along the heading at the start minus the distance the position
//    reference moved (control/controller_memory.h), from the start. At standstill the reference stays
//    put and the offset is the displacement from where the vehicle was pushed. The travel is its
//    largest magnitude, the final offset its value at the window's end (the position feedback brings a
//    balanced vehicle back to its reference, so it should be small).
//  - settled: from the last sample where |speed change| >= settleSpeed or |pitch change| >= settlePitch,
//    the vehicle stayed within both for at least settleHold seconds before the window ended; the
//    settling time is that last sample's time minus the start.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "control/controller_memory.h"
#include "core/fields.h"
#include "core/simbody.h"
#include "core/units.h"
#include "model/disturbance_spec.h"
#include "model/external_forces.h"
#include "model/rig.h"
#include "sim/run_monitor.h"

namespace ridersim::sim {

struct DisturbanceResponse {
  double start = 0, end = 0;   ///< the force's pulse [s]
  double windowEnd = 0;        ///< the next force's start, or +infinity [s]
  bool observed = false;       ///< a sample at or after the start was seen
  double pitch0 = 0, speedError0 = 0, reference0 = 0;  ///< at the start [rad, m/s, m]
  SimTK::Vec3 position0{0}, heading0{1, 0, 0};         ///< axle midpoint on the ground, heading [m, 1]
  SimTK::Vec3 direction{0};    ///< the force's direction, once it acts (unit, Ground)
  double peakPitch = 0, peakPitchTime = 0;   ///< largest |pitch change| [rad], when [s]
  double peakSpeedChange = 0;                ///< largest |speed change| [m/s]
  double travel = 0, travelTime = 0;         ///< largest |offset| [m], when [s]
  double lastUnsettled = 0;                  ///< last sample outside the settling band [s]
  double lastTime = 0;                       ///< last sample in the window [s]
  double finalOffset = 0;                    ///< the offset at the last sample [m]
};

class DisturbanceMonitor : public SimTK::PeriodicEventHandler, public RunMonitor {
 public:
  DisturbanceMonitor(const model::Rig& rig, const control::ControllerMemory& memory, const model::ExternalForces& forces,
                     std::vector<model::ExternalForceSpec> specs, double period);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// Per push or gust, in the scenario's order: the vehicle's answer.
  const std::vector<DisturbanceResponse>& responses() const { return out_; }
  /// disturbances.forces: each push or gust as applied, and the vehicle's answer.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;
  /// Takes the sample `state` (realized to Velocity at least).
  void observe(const SimTK::State& state) const;

 private:
  void observeOne(const SimTK::State& state, int k) const;

  const model::Rig& rig_;
  control::ControllerMemory memory_;
  const model::ExternalForces& forces_;
  std::vector<model::ExternalForceSpec> specs_;
  mutable std::vector<DisturbanceResponse> out_;
};

/// Whether the response settled within its window (see the header comment), given its force's spec.
bool settled(const DisturbanceResponse& r, const model::ExternalForceSpec& spec);

/// The vehicle's answer to one push or gust, as the monitor measured it.
struct ResponseResult {
  double windowEnd = 0, peakPitch = 0, peakPitchTime = 0, peakSpeedChange = 0, travel = 0, travelTime = 0;
  double finalOffset = 0;
  bool settled = false;
  double settleSpeed = 0, settlePitch = 0;
  std::optional<double> settlingTime;  ///< empty: not settled

  template <class V>
  void fields(V& v) {
    const double deg = units::kDegreesPerRadian;
    v.number({"window_end_s", "the last sample of the force's window"}, windowEnd);
    v.number(fields::Info{"peak_pitch_change_deg", "largest |pitch change| from the start"}.out("deg", deg).column(),
             peakPitch);
    v.number({"peak_pitch_time_s", "when"}, peakPitchTime);
    v.number(fields::Info{"travel_m", "largest |offset| from the position reference"}.column(), travel);
    v.number(fields::Info{"peak_speed_change_m_per_s", "largest |speed change| from the start"}.column(),
             peakSpeedChange);
    v.number({"travel_time_s", "when"}, travelTime);
    v.number({"final_offset_m", "the offset at the window's end"}, finalOffset);
    v.flag({"settled", "stayed within the settling band long enough before the window ended"}, settled);
    v.number({"settle_speed_m_per_s", "the settling band's speed"}, settleSpeed);
    v.number(fields::Info{"settle_pitch_deg", "the settling band's pitch"}.out("deg", deg), settlePitch);
    v.optionalNumber(fields::Info{"settling_time_s", "from the start to the last sample outside the band"}
                         .orAbsent()
                         .column(),
                     settlingTime);
  }
};

/// One push or gust: what it was (its impulse from its pulse, force_pulse.h), the hand estimate of the
/// speed change it gives the whole system (J / total mass), and the response the monitor measured.
struct ForceResult {
  std::string key, segment;
  model::ExternalForceKind kind = model::ExternalForceKind::Push;
  std::array<double, 3> point{}, direction{};
  double force = 0, start = 0, rise = 0, hold = 0, fall = 0, end = 0, impulse = 0, handEstimate = 0;
  std::optional<ResponseResult> response;  ///< empty: no sample in its window

  template <class V>
  void fields(V& v) {
    v.text({"key", "where the scenario gives it"}, key);
    v.choice({"kind", "push or gust"}, kind);
    v.text({"segment", "the segment it acts on"}, segment);
    v.value({"point_m", "where, in the segment's frame"}, point);
    v.number({"force_N", "the pulse's magnitude"}, force);
    v.number({"start_s", "the pulse's start"}, start);
    v.number({"rise_s", "its rise"}, rise);
    v.number({"hold_s", "its hold"}, hold);
    v.number({"fall_s", "its fall"}, fall);
    v.number({"end_s", "its end"}, end);
    v.number({"impulse_N_s", "the pulse's impulse"}, impulse);
    v.value({"direction", "the force's direction once it acts (Ground)"}, direction);
    v.number({"hand_estimate_speed_change_m_per_s", "impulse / total mass"}, handEstimate);
    v.optionalSection(fields::Info{"response", "the vehicle's answer"}.orAbsent(), response);
  }
};

struct PayloadResult {
  std::string key, attachedTo;
  double mass = 0;
  std::array<double, 3> position{};

  template <class V>
  void fields(V& v) {
    v.text({"key", "where the scenario gives it"}, key);
    v.number({"mass_kg", "its mass"}, mass);
    v.text({"attached_to", "chassis, handlebar or a segment"}, attachedTo);
    v.value({"position_m", "where, in the frame it is attached to"}, position);
  }
};

/// summary.json's disturbances.
struct DisturbancesResult {
  std::vector<ForceResult> forces;
  std::vector<PayloadResult> payloads;
  double payloadMass = 0, totalMass = 0;

  template <class V>
  void fields(V& v) {
    v.sections(fields::Info{"forces", "each push or gust, in the scenario's order"}.columns(90, "disturbance_"),
               forces);
    v.sections({"payloads", "each payload"}, payloads);
    v.number({"payload_mass_kg", "all payloads"}, payloadMass);
    v.number({"total_mass_kg", "vehicle, driver and payloads"}, totalMass);
  }
};

/// The disturbances' result but for the forces, which their monitor adds (DisturbanceMonitor::writeResults).
DisturbancesResult disturbancesResultOf(const model::DisturbanceSpec& spec, double payloadMass, double totalMass);

}  // namespace ridersim::sim
