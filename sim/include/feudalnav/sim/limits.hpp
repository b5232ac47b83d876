// Limits every scene and episode reader applies to the values it stores, so
// that what passes a reader is safe downstream (Embree asserts on rays that
// float arithmetic turned infinite). docs/sim-navigation.md lists them.
#pragma once

namespace fn::sim {

/// Largest |coordinate| of a vertex, an episode position or a map origin, metres (100 km).
constexpr double kMaxCoordinate = 1e5;
/// Largest wall height of an occupancy map's extruded walls, metres.
constexpr double kMaxWallHeight = 100.0;

/// True when |v| <= kMaxCoordinate (false for NaN and inf).
inline bool coordinate_ok(double v) { return v >= -kMaxCoordinate && v <= kMaxCoordinate; }

}  // namespace fn::sim
