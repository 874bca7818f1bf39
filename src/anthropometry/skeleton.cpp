#include "anthropometry/skeleton.h"

#include "core/yaml_vec3.h"

namespace ridersim::anthropometry {

namespace {

using yaml::Node;
using yaml::Range;

Skeleton readSkeleton(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"hip_half_spacing_of_stature", "shoulder_half_spacing_of_stature",
                 "ankle_height_of_stature", "foot", "head_neck"});
  Skeleton s;
  s.file = doc.file();
  const Range fraction = Range::closed(0.0, 1.0);
  s.hipHalfSpacing = root.number("hip_half_spacing_of_stature", fraction);
  s.shoulderHalfSpacing = root.number("shoulder_half_spacing_of_stature", fraction);
  s.ankleHeight = root.number("ankle_height_of_stature", fraction);

  const Node foot = root.child("foot");
  foot.onlyKeys({"heel_x_of_length", "heel_height_of_ankle_height", "toe_x_of_length",
                 "toe_height_of_ankle_height", "metatarsal_head_x_of_length",
                 "metatarsal_head_height_of_ankle_height"});
  s.foot.heelX = foot.number("heel_x_of_length", Range::closed(-1.0, 0.0));
  s.foot.heelHeight = foot.number("heel_height_of_ankle_height", fraction);
  s.foot.toeX = foot.number("toe_x_of_length", fraction);
  s.foot.toeHeight = foot.number("toe_height_of_ankle_height", fraction);
  s.foot.metatarsalX = foot.number("metatarsal_head_x_of_length", fraction);
  s.foot.metatarsalHeight = foot.number("metatarsal_head_height_of_ankle_height", fraction);

  const Node hn = root.child("head_neck");
  hn.onlyKeys({"neck_mass_share", "neck_length_of_stature", "neck_radii_of_length",
               "head_length_of_stature"});
  s.headNeck.neckMassShare = hn.number("neck_mass_share", Range::closed(0.0, 0.9));
  s.headNeck.neckLength = hn.number("neck_length_of_stature", Range::closed(0.001, 0.5));
  s.headNeck.neckRadii = yaml::vec3(hn, "neck_radii_of_length", Range::closed(0.001, 5));
  s.headNeck.headLength = hn.number("head_length_of_stature", Range::closed(0.01, 0.5));
  if (s.foot.toeX <= s.foot.metatarsalX)
    foot.errorAt("toe_x_of_length", "the toe tip must lie in front of the metatarsal heads");
  doc.finish();
  return s;
}

}  // namespace

Skeleton loadSkeleton(const std::string& file) {
  return yaml::readFile(file, readSkeleton);
}

Skeleton parseSkeleton(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readSkeleton);
}

}  // namespace ridersim::anthropometry
