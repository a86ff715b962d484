#pragma once
// Unit constants: the model is SI; charts and reports may speak nautical miles and knots.

namespace vochart {

inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMetresPerCable = 185.2;
inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;

constexpr double knots_to_mps(double kn) { return kn * kMpsPerKnot; }
constexpr double mps_to_knots(double mps) { return mps / kMpsPerKnot; }
constexpr double nm_to_m(double nm) { return nm * kMetresPerNauticalMile; }
constexpr double m_to_nm(double m) { return m / kMetresPerNauticalMile; }

}  // namespace vochart
