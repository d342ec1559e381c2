#include "fascia/sim/output_folder.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace fascia {

namespace fs = std::filesystem;

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Converged: return "converged";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

bool is_series_file_name(const std::string& file_name) {
  static const std::regex pattern(R"(.+_(surface|frames|points)_[0-9]{5}\.vtu)");
  return std::regex_match(file_name, pattern);
}

namespace {

/// A file can be created, written and removed in `dir`.
void check_writable(const fs::path& dir) {
  const fs::path probe = dir / ".fascia_write_check";
  {
    std::ofstream out(probe);
    if (!out || !(out << "ok\n") || !out.flush())
      throw OutputFolderError("output folder " + dir.string() + ": cannot write files there");
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

void remove_earlier_run(const fs::path& dir) {
  std::error_code ec;
  for (const char* name : {"summary.json", "summary.json.tmp", "scene.pvd"}) fs::remove(dir / name, ec);
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    if (is_series_file_name(entry.path().filename().string())) fs::remove(entry.path(), ec);
  }
}

}  // namespace

void prepare_output_folder(const std::string& dir) {
  if (dir.empty()) throw OutputFolderError("output folder: the name is empty");
  std::error_code ec;
  const fs::path path(dir);
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw OutputFolderError("output folder " + dir + ": exists and is not a folder");
  fs::create_directories(path, ec);
  if (ec) throw OutputFolderError("output folder " + dir + ": cannot create it (" + ec.message() + ")");
  check_writable(path);
  remove_earlier_run(path);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out || !(out << text) || !out.flush()) throw OutputFolderError("cannot write " + path);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw OutputFolderError("cannot write " + path + " (" + ec.message() + ")");
}

}  // namespace fascia
