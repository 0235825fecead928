// libFuzzer target for the scene parser (CMake option SISPH_FUZZ, clang only, outside CI):
// any input is either a scene or one InputError; a scene parsed once parses again from its own
// echo (scene_to_yaml) to the same YAML. Anything else (another exception, a crash, a sanitizer
// report) is a bug. Run: build-fuzz/bin/fuzz_scene -max_total_time=600 CORPUS_DIR SEED_DIRS...
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sisph::Scene scene;
  try {
    scene = sisph::parse_scene(text, "fuzz.yaml");
  } catch (const sisph::InputError&) {
    return 0;
  }
  const std::string echo = sisph::scene_to_yaml(scene);
  const sisph::Scene again = sisph::parse_scene(echo, "fuzz.yaml");  // must not throw
  if (sisph::scene_to_yaml(again) != echo) std::abort();
  return 0;
}
