#pragma once
/// @file
/// The output folder of a run: made and checked for writing before anything is solved, cleared
/// of an earlier run's files (so that a reader never takes an old summary.json or stale .vtu
/// files for the new run's), and the status a run reports in summary.json.

#include <stdexcept>
#include <string>

namespace fascia {

/// What summary.json's "status" says: written as "running" when a run starts, and replaced by
/// the outcome when it ends.
enum class RunStatus { Running, Converged, Diverged, Interrupted };

const char* run_status_name(RunStatus status);

/// Thrown when the output folder cannot be made or written; says which folder and why.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `dir` if needed, checks that a file can be written in it (throws OutputFolderError),
/// and removes the files an earlier run of Fascia wrote there: summary.json (and its .tmp),
/// scene.pvd and the `<block>_NNNNN.vtu` series. Other files are left alone.
void prepare_output_folder(const std::string& dir);

/// True for a file name that Fascia's VTK series writes: `<name>_(surface|frames|points)_NNNNN.vtu`.
bool is_series_file_name(const std::string& file_name);

/// Writes `text` to `path` through a temporary file and a rename, so that a reader sees the old
/// file or the new one, never a half-written one.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace fascia
