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
/// Largest number of JSON values (numbers, strings, arrays, objects...) and
/// deepest nesting of an episode file: they bound the parsed document's memory
/// (about 100 bytes a value at most, so ~400 MiB) whatever the text's size. An
/// NRNS episode holds about 30 values.
constexpr std::uint64_t kMaxEpisodeJsonValues = std::uint64_t(4) << 20;
constexpr int kMaxEpisodeJsonDepth = 64;
/// Largest occupancy-map image file.
constexpr std::uint64_t kMaxMapImageBytes = std::uint64_t(512) << 20;
/// Largest mesh file, and each file it names (an OBJ's material libraries, a
/// glTF's external buffers). Gibson's largest scans are a few hundred MiB.
constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 30;
/// Largest texture image a mesh names; a larger one (or one that is not a
/// regular file) is treated as missing: the material's colour is used.
constexpr std::uint64_t kMaxTextureFileBytes = std::uint64_t(256) << 20;

/// True when `path` is a regular file of at most `max_bytes` (no exception).
bool is_regular_file_within(const std::string& path, std::uint64_t max_bytes);

/// Most pixels of an occupancy-map image (8192 x 8192; 410 x 410 m at 0.05 m), the
/// navigation grid's own cell limit: a larger map would be refused there after seconds of work.
constexpr std::uint64_t kMaxMapPixels = std::uint64_t(1) << 26;

/// Throws std::runtime_error("<path>: <what> ...") unless `path` is a regular
/// file of at most `max_bytes` (a device, FIFO or directory would be read for
/// ever or fail obscurely).
void check_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what);

}  // namespace fn::sim
