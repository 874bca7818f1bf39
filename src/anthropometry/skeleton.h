#pragma once
// The joint-centre layout shared by every segment table: joint spacings, foot landmarks and the
// head/neck split, as fractions of stature (bodies/anthropometry/skeleton.yaml, which cites them).

#include <string>

#include "core/simbody.h"

namespace ridersim::anthropometry {

struct FootShape {
  double heelX = 0, heelHeight = 0;  ///< heel (pternion): x per foot length, height per ankle height
  double toeX = 0, toeHeight = 0;    ///< toe tip
  double metatarsalX = 0, metatarsalHeight = 0;  ///< head of metatarsal II
};

struct HeadNeckSplit {
  double neckMassShare = 0;    ///< neck mass / head + neck mass
  double neckLength = 0;       ///< per stature
  SimTK::Vec3 neckRadii;       ///< radii of gyration about x, y, z, per neck length
  double headLength = 0;       ///< head-neck joint to vertex, per stature
};

struct Skeleton {
  std::string file;
  double hipHalfSpacing = 0;       ///< per stature
  double shoulderHalfSpacing = 0;  ///< per stature
  double ankleHeight = 0;          ///< ankle joint centre above the sole, per stature
  FootShape foot;
  HeadNeckSplit headNeck;
};

/// Reads a skeleton file; throws InputError listing every problem.
Skeleton loadSkeleton(const std::string& file);
Skeleton parseSkeleton(const std::string& text, const std::string& name);

}  // namespace ridersim::anthropometry
