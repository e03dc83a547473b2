#pragma once
// Units: inch, pound-force, second throughout (mass in lb*s^2/in), as the paper.
namespace railcar::units {

/// Standard gravity used by the paper (App. C-4 footnote "g = 386.4 in/sec^2";
/// listing line 000270 G=32.2*12.).
inline constexpr double kGravity_in_per_s2 = 386.4;

/// 1 mph = 5280*12/3600 in/s = 17.6 in/s (listing line 000263: OMGA=PI*SPEED*17.6/RL).
inline constexpr double kInPerSecPerMph = 17.6;
/// 1 ft = 12 in (definition).
inline constexpr double kInPerFt = 12.0;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;

}  // namespace railcar::units
