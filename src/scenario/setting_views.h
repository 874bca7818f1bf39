#pragma once
// The scenario's values that are not one number, flag, name or section (core/fields.h, `custom`): each
// is a view, built in a struct's fields() over the members it fills and the settings read before it
// that it depends on (a speed profile starts at the initial speed), with its reader, its JSON and the
// reference's description beside it. The readers that need the loader's checks (the folder name, a
// profile, the camera views, the disturbances) are scenario_loader.cpp's; the rest, and every writer
// and description, are in setting_views.cpp.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/pole_placement.h"
#include "control/reference_profile.h"
#include "core/field_reference.h"
#include "core/yaml_reader.h"
#include "model/disturbance_spec.h"
#include "model/driver_kind.h"
#include "scenario/profile_segments.h"

namespace ridersim::scenario {

struct OutputSpec;

/// `name`: it names the default output folder out/<name>, so it must be a plain folder name.
struct FolderNameView {
  std::string& name;
};

/// `setpoint.speed` or `setpoint.yaw_rate`: a list of segments (hold, ramp, step, table) from `initial`;
/// absent: `initial` throughout.
struct ProfileView {
  control::ReferenceProfile& profile;
  ProfileQuantity quantity;
  const double& initial;  ///< [SI] the value the profile starts from
  /// The key that sets the same reference another way (the speed: driver_lean); empty: none. A file
  /// gives exactly one of the two.
  std::string alternative = {};
};

/// `controller.gains`: 'design' (at start-up) or the four gains.
struct GainsView {
  std::optional<std::array<double, 4>>& gains;
};

/// `controller.poles`: "a ± bi, ..." text of four design poles.
struct PolesView {
  std::vector<control::Pole>& poles;
};

/// A fixed step's range [s]: at least 10 µs (the tire's stiffest mode needs no less), at most 10 ms.
inline const yaml::Range kFixedStepRange = yaml::Range::closed(1e-5, 0.01);

/// `simulation.step_s`: a fixed step [s] or 'auto' (0).
struct StepView {
  double& step;
};

/// A list of camera views (`outputs.snapshots.views`), each one the renderer knows.
struct ViewListView {
  std::vector<std::string>& views;
};

/// A point or a position [x, y, z] (`point_m`, `position_m` of a disturbance), each within `range`.
struct Vec3View {
  std::array<double, 3>& value;
  yaml::Range range;
};

/// A force's `direction`: forward/backward/left/right (horizontal, relative to the heading at its
/// start) or a vector in Ground, normalised (then `ground` holds it).
struct DirectionView {
  model::ForceDirection& direction;
  std::array<double, 3>& ground;
};

/// `disturbances`: pushes, gusts and payloads; a segment needs the segmented driver and a force must
/// begin within the run.
struct DisturbancesView {
  model::DisturbanceSpec& disturbances;
  const model::DriverKind& driver;
  double duration;  ///< [s] the run's (the longest run's if the file's is bad)
};

void readField(const yaml::Node& parent, const std::string& key, FolderNameView& v);
void readField(const yaml::Node& parent, const std::string& key, ProfileView& v);
void readField(const yaml::Node& parent, const std::string& key, GainsView& v);
void readField(const yaml::Node& parent, const std::string& key, PolesView& v);
void readField(const yaml::Node& parent, const std::string& key, StepView& v);
void readField(const yaml::Node& parent, const std::string& key, ViewListView& v);
void readField(const yaml::Node& parent, const std::string& key, Vec3View& v);
void readField(const yaml::Node& parent, const std::string& key, DirectionView& v);
void readField(const yaml::Node& parent, const std::string& key, DisturbancesView& v);

nlohmann::json fieldJson(const FolderNameView& v);
nlohmann::json fieldJson(const ProfileView& v);
nlohmann::json fieldJson(const GainsView& v);
nlohmann::json fieldJson(const PolesView& v);
nlohmann::json fieldJson(const StepView& v);
nlohmann::json fieldJson(const ViewListView& v);
nlohmann::json fieldJson(const Vec3View& v);
nlohmann::json fieldJson(const DirectionView& v);
nlohmann::json fieldJson(const DisturbancesView& v);

/// The keys of a profile's segments (scenario/profile_segments.h), for the reference.
void listFieldKeys(const ProfileView& v, const std::string& prefix, std::vector<fields::KeyRow>& rows);
/// The keys of a push, a gust and a payload (scenario/disturbance_items.h), for the reference.
void listFieldKeys(const DisturbancesView& v, const std::string& prefix, std::vector<fields::KeyRow>& rows);

std::string fieldKind(const FolderNameView*);
std::string fieldKind(const ProfileView*);
std::string fieldKind(const GainsView*);
std::string fieldKind(const PolesView*);
std::string fieldKind(const StepView*);
std::string fieldKind(const ViewListView*);
std::string fieldKind(const Vec3View*);
std::string fieldKind(const DirectionView*);
std::string fieldKind(const DisturbancesView*);

}  // namespace ridersim::scenario
