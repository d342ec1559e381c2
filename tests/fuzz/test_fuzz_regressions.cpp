// Replays the inputs of fuzz/regressions/NAME/ (each once found a crash or a sanitizer report in
// fuzz_NAME, docs/reliability.md "Fuzzing") and the seeds of fuzz/corpus/NAME/ through the
// harnesses' entry points. A harness returns 0 when the input is accepted or rejected with the
// expected exception; anything else (another exception, a crash, a sanitizer report in the
// `fuzz` preset's build) fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int fuzz_scene_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_gmsh_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_vtk_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_vtu_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_stl_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_obj_one_input(const uint8_t* data, size_t size);
extern "C" int fuzz_check_one_input(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;
using Harness = int (*)(const uint8_t*, size_t);

/// The files of fuzz/FOLDER/NAME, sorted (none if the folder does not exist).
std::vector<fs::path> inputs(const std::string& folder, const std::string& name) {
  const fs::path dir = fs::path(FASCIA_SOURCE_DIR) / "fuzz" / folder / name;
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

int replay(Harness harness, const std::string& folder, const std::string& name) {
  int count = 0;
  for (const fs::path& file : inputs(folder, name)) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(harness(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++count;
  }
  return count;
}

struct Case {
  const char* name;
  Harness harness;
};
const Case kCases[] = {{"scene", fuzz_scene_one_input}, {"gmsh", fuzz_gmsh_one_input}, {"vtk", fuzz_vtk_one_input},
                       {"vtu", fuzz_vtu_one_input},     {"stl", fuzz_stl_one_input},   {"obj", fuzz_obj_one_input},
                       {"check", fuzz_check_one_input}};

}  // namespace

TEST(FuzzRegressions, ReplayThroughTheHarnesses) {
  int total = 0;
  for (const Case& c : kCases) total += replay(c.harness, "regressions", c.name);
  RecordProperty("inputs", total);
}

// The seeds, except check's (building the examples' models takes seconds each under the
// sanitizers; test_examples covers them).
TEST(FuzzRegressions, SeedCorporaPassTheHarnesses) {
  for (const Case& c : kCases)
    if (std::string(c.name) != "check") {
      EXPECT_GT(replay(c.harness, "corpus", c.name), 0) << c.name;
    }
}
