#pragma once
// Shared by the libFuzzer harnesses of fuzz/: temporary files for the readers that take a path,
// and the expected exceptions (a reader or the loader rejecting a bad input is the right answer;
// anything else escaping, a crash or a sanitizer report is a finding).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace fascia_fuzz {

/// The input as a string.
inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes the input to /dev/shm/fascia-fuzz-PID.EXT (in memory) and returns the path; the same
/// file is overwritten by every input of the process.
inline std::string write_temp(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/fascia-fuzz-" + std::to_string(getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::logic_error("fuzz harness: cannot write " + path);
  if (size > 0 && std::fwrite(data, 1, size, f) != size) {
    std::fclose(f);
    throw std::logic_error("fuzz harness: cannot write " + path);
  }
  std::fclose(f);
  return path;
}

}  // namespace fascia_fuzz
