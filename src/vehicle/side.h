#pragma once
// Which side of the vehicle: the driver's left is -z, the right is +z (vehicle frame z points right).

namespace ridersim {

enum class Side { Left = 0, Right = 1 };

inline constexpr Side kBothSides[2] = {Side::Left, Side::Right};

/// +1 for the right side, -1 for the left: the sign of z of that side's parts.
inline constexpr double lateralSign(Side side) { return side == Side::Right ? 1.0 : -1.0; }

inline constexpr int sideIndex(Side side) { return static_cast<int>(side); }

}  // namespace ridersim
