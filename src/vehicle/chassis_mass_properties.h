#pragma once
// The chassis' mass, centre of mass and inertia, derived from the paper's lumped values.
//
// The paper gives only the lumped body "driver + base" (Table IV: M, J about its COM, l above the
// axle) and the driver alone (section V: M_D, J_D); the chassis is what remains:
//   m_c = M - M_D
//   y_c = (M·l - M_D·h_D) / m_c                       (COM height above the axle; h_D = driver COM)
//   J_c = J - J_D - M_D·(h_D - l)² - m_c·(l - y_c)²   (pitch inertia about the chassis COM)
// With Table IV and h_D = 0.971 m this is a 22 kg chassis whose COM is 0.085 m below the axle and whose
// pitch inertia is only 0.026 kg·m²: a heavy, flat battery base (Fig. 2).
//
// Roll and yaw inertias are not in the paper. The chassis is taken as an equivalent uniform box of the
// base's width W (z) whose length and height keep the base's aspect ratio L:H and are scaled so that the
// box has the pitch inertia J_c, i.e. box sides (s·L, s·H, W) with m_c·s²·(L² + H²)/12 = J_c. Then
//   J_roll = J_c·H²/(L² + H²) + m_c·W²/12,   J_yaw = J_c·L²/(L² + H²) + m_c·W²/12,
// which satisfies the triangle inequality for every J_c >= 0 (it is a real box).
//
// Frame: the vehicle frame (origin on the axle midway between the wheels, x forward, y up, z right).

namespace ridersim::vehicle {

struct VehicleSpec;

struct ChassisMassProperties {
  double mass = 0;          ///< [kg]
  double comAboveAxle = 0;  ///< [m] y of the COM in the vehicle frame (negative: below the axle)
  double rollInertia = 0;   ///< [kg·m²] about x through the COM
  double yawInertia = 0;    ///< [kg·m²] about y through the COM
  double pitchInertia = 0;  ///< [kg·m²] about z through the COM
};

/// The derivation above, without validation (the pitch inertia may come out <= 0 for bad data).
ChassisMassProperties deriveChassisMassProperties(const VehicleSpec& spec);

}  // namespace ridersim::vehicle
