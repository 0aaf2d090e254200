// libFuzzer target over the scene schema's readers, with the scene keys as its
// dictionary (tests/data/fuzz/scene.dict). The first byte picks the input:
//   0 scene YAML, 1 render YAML, 2 scene archive bytes (what volume files hold).
// Only SceneError may leave a YAML reader, and only std::runtime_error the
// archive decoder. An accepted scene must encode canonically: decoding its
// archive and encoding again gives the same bytes. Anything else (a crash, a
// sanitizer report, another exception, a broken round trip) is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "murk/core/scene/render_desc.h"
#include "murk/core/scene/scene_archive.h"
#include "murk/core/scene/scene_loader.h"

namespace {

void require_canonical(const murk::scene::SceneDesc& scene) {
  const std::string bytes = murk::scene::encode_scene(scene);
  if (murk::scene::encode_scene(murk::scene::decode_scene(bytes)) != bytes) {
    std::fprintf(stderr, "scene archive does not round-trip (%zu bytes)\n", bytes.size());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace murk::scene;
  if (size < 1) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0:
      try {
        require_canonical(load_scene_string(std::string(rest), "fuzz"));
      } catch (const SceneError&) {
      }
      break;
    case 1:
      try {
        load_render_string(std::string(rest), "fuzz");
      } catch (const SceneError&) {
      }
      break;
    default:
      try {
        require_canonical(decode_scene(rest));
      } catch (const std::runtime_error&) {
      }
      break;
  }
  return 0;
}
