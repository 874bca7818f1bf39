#pragma once
// Unit conversions used at the file boundary. Everything inside ridersim is SI
// (m, kg, s, N, N·m, rad); data files name their units in their keys (`_mm`, `_deg`, ...).

namespace ridersim::units {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double kMillimetre = 1e-3;              ///< m per mm
inline constexpr double kCentimetre = 1e-2;              ///< m per cm
inline constexpr double kKgMm2 = 1e-6;                   ///< kg·m² per kg·mm²
inline constexpr double kKgCm2 = 1e-4;                   ///< kg·m² per kg·cm²
inline constexpr double kNewtonPerMm = 1e3;              ///< N/m per N/mm
inline constexpr double kNewtonSecondPerMm = 1e3;        ///< N·s/m per N·s/mm
inline constexpr double kMillisecond = 1e-3;             ///< s per ms
inline constexpr double kDegree = kPi / 180.0;           ///< rad per degree
inline constexpr double kDegreesPerRadian = 180.0 / kPi;  ///< degree per rad (for outputs)
inline constexpr double kRpm = 2.0 * kPi / 60.0;         ///< rad/s per rev/min

/// Standard gravity [m/s²] (the value the paper's Adams model uses by default).
inline constexpr double kStandardGravity = 9.80665;

}  // namespace ridersim::units
