#pragma once
// The typed scene in a compact binary form: what volume files and the server's
// catalogue keep, and what a content id hashes. It is canonical: scenes that
// read the same give the same bytes, however they were written (YAML or a
// proto message, 0.05 or 5e-2, a preset name or its values). Reading it back
// runs no loader and parses no text. Each struct's `fields` (scene_desc.h,
// water_iop.h) says what is kept.

#include <cstdint>
#include <string>
#include <string_view>

#include "murk/core/scene/scene_desc.h"

namespace murk::scene {

// Bumped when the encoding or a struct's fields change.
inline constexpr std::uint32_t kSceneArchiveVersion = 2;  // 2: cables carry a burial profile

std::string encode_scene(const SceneDesc& scene);
// Throws std::runtime_error on bytes that are not an encoded scene of this version.
SceneDesc decode_scene(std::string_view bytes);

}  // namespace murk::scene
