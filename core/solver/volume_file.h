#pragma once
// Solved volumes on disk (docs/volume-format.md): "MURKVOL1", a version, the
// payload (the scene's archive, grid, media, SH sources, seabed irradiance,
// report) and a 64-bit FNV-1a checksum of the payload (base/hash.h). Written
// durably (base/durable_file.h: a temporary file, fsync, rename, fsync of the
// folder), so a reader never sees a torn file, even after a power cut.

#include <string>

#include "murk/core/solver/solver.h"

namespace murk::solver {

// 4: the scene as its typed archive (scene_archive.h) instead of YAML text.
inline constexpr std::uint32_t kVolumeFormatVersion = 7;

// Throws std::system_error when the file cannot be written (ENOSPC: the disk is full).
void write_volume(const SolvedVolume& v, const std::string& path);
// Throws std::runtime_error on a missing, truncated, corrupt or foreign file,
// or an unsupported version. The scene comes back typed; no text is parsed.
SolvedVolume read_volume(const std::string& path);

}  // namespace murk::solver
