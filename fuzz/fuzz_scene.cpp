// libFuzzer harness: scene YAML text -> load_scene_from_string (the parser and the validation of
// docs/scene-format.md). A SceneError is the expected answer to a bad scene; any other exception,
// a crash or a sanitizer report is a finding. The file name is examples/fuzz.yaml so that mesh
// paths of the seeds (meshes/*.msh) resolve; the loader only checks those files, it does not read them.
#include <cstddef>
#include <cstdint>

#include "fascia/scene/scene_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fascia_fuzz::text_of(data, size);
  try {
    (void)fascia::load_scene_from_string(text, FASCIA_SOURCE_DIR "/examples/fuzz.yaml");
  } catch (const fascia::SceneError&) {
  }
  return 0;
}
