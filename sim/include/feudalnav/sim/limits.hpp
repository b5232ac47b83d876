// Limits every scene and episode reader applies to the values it stores, so
// that what passes a reader is safe downstream (Embree asserts on rays that
// float arithmetic turned infinite). docs/sim-navigation.md lists them.
#pragma once

#include <cstdint>
#include <string>

namespace fn::sim {

/// Largest |coordinate| of a vertex, an episode position or a map origin, metres (100 km).
constexpr double kMaxCoordinate = 1e5;
/// Largest wall height of an occupancy map's extruded walls, metres.
constexpr double kMaxWallHeight = 100.0;

/// True when |v| <= kMaxCoordinate (false for NaN and inf).
inline bool coordinate_ok(double v) { return v >= -kMaxCoordinate && v <= kMaxCoordinate; }

/// Largest episode file (compressed) and its decompressed JSON.
constexpr std::uint64_t kMaxEpisodeFileBytes = std::uint64_t(256) << 20;
constexpr std::uint64_t kMaxEpisodeJsonBytes = std::uint64_t(256) << 20;
/// Largest occupancy-map image file.
constexpr std::uint64_t kMaxMapImageBytes = std::uint64_t(512) << 20;

/// Throws std::runtime_error("<path>: <what> ...") unless `path` is a regular
/// file of at most `max_bytes` (a device, FIFO or directory would be read for
/// ever or fail obscurely).
void check_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what);

}  // namespace fn::sim
