#pragma once
// Solved volumes on disk (docs/volume-format.md): "MURKVOL1", a version, the
// payload (the scene's YAML, grid, media, SH sources, seabed irradiance,
// report) and a 64-bit FNV-1a checksum of the payload. Written atomically
// (a temporary file, then rename), so a reader never sees a torn file.

#include <string>

#include "murk/core/solver/solver.h"

namespace murk::solver {

// 2: vehicle lamps solved apart (vehicle_source, seabed_diffuse_vehicle).
inline constexpr std::uint32_t kVolumeFormatVersion = 3;

// Throws std::runtime_error when the file cannot be written.
void write_volume(const SolvedVolume& v, const std::string& path);
// Throws std::runtime_error on a missing, truncated, corrupt or foreign file,
// or an unsupported version. Rebuilds the scene from its YAML.
SolvedVolume read_volume(const std::string& path);

// The payload's checksum (FNV-1a, 64 bit).
std::uint64_t fnv1a64(const void* data, std::size_t size);

}  // namespace murk::solver
