#pragma once
/// A run's output folder as one unit: every file is written into a staging folder beside the
/// target, and the staging folder then takes the target's place at once (the previous run's
/// files go as a whole, never mixed with the new ones). A folder that holds files pericontact
/// did not write is refused unless forced. A manifest (.pericontact) in each output folder
/// lists what pericontact wrote there.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pericontact {

/// Where the bytes of a streamed file go.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const void* data, std::size_t bytes) = 0;
  void write(const std::string& text) { write(text.data(), text.size()); }
};

/// A sink that collects the bytes in a string.
class StringSink : public ByteSink {
 public:
  using ByteSink::write;
  void write(const void* data, std::size_t bytes) override {
    text.append(static_cast<const char*>(data), bytes);
  }
  std::string text;
};

/// A file to write: its name in the output folder (sub-folders with '/') and its bytes, given
/// as `content` or, for large arrays, as `stream`, which writes them to a sink when the file is
/// written (it refers to the result it came from, which must outlive the file).
struct OutputFile {
  std::string name;
  std::string content;
  std::function<void(ByteSink&)> stream = {};
  /// The file's bytes in memory (content, or what stream writes).
  std::string bytes() const;
};

/// The manifest's file name inside every output folder.
inline constexpr const char* kOutputManifest = ".pericontact";

class OutputFolder {
 public:
  /// The folder `dir` names, resolved once for the check and the commit: absolute, symbolic
  /// links and ".." resolved through the file system where the path exists ("missing/../x" is
  /// x, "link/../x" lies beside the link's target), the rest lexically. A link to a folder
  /// names that folder (it is replaced, the link kept). Throws InputError (key "output") for a
  /// link to nothing or a path that cannot be resolved.
  static std::string resolve(const std::string& dir);
  /// Throws InputError (key "output") where `dir` cannot take a run's output: a file, the
  /// current folder or one above it, or (unless `force`) a folder that holds files pericontact
  /// did not write (naming a few of them). Nothing is changed.
  static void check(const std::string& dir, bool force);

  /// Checks `dir` and creates the staging folder beside it (its parent folders as needed).
  /// Throws InputError as check() does, std::runtime_error where the folder cannot be made.
  OutputFolder(std::string dir, bool force);
  /// Removes the staging folder unless committed.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Writes one file into the staging folder. Throws std::runtime_error naming the path and
  /// the system's reason ("No space left on device"); the part written is removed.
  void write(const std::string& name, const std::string& content);
  /// Writes a file, streamed where it has a stream (through a buffer of 1 MiB).
  void write(const std::string& name, const OutputFile& file);
  void write(const std::vector<OutputFile>& files);
  /// Removes the sub-folder `prefix` of the staging folder and what was written into it: a run
  /// of a family that failed half-way leaves nothing behind.
  void discard(const std::string& prefix);
  /// Swaps the staging folder in for the target, which then holds exactly what was written
  /// (and the manifest). The target is checked again first, as at the start: files put there
  /// meanwhile throw InputError and are kept. Throws std::runtime_error where the swap fails,
  /// leaving the previous folder as it was.
  void commit();

  const std::string& dir() const { return dir_; }
  /// The folder written: dir() resolved (resolve()).
  const std::string& target() const { return target_; }

 private:
  static void check_resolved(const std::string& dir, const std::string& resolved, bool force,
                             bool at_commit);
  std::string dir_;
  std::string target_;
  bool force_ = false;
  std::string staging_;
  std::vector<std::string> written_;
  std::vector<std::string> created_;  ///< parent folders made for the staging folder, deepest first
  bool committed_ = false;
};

/// Writes `files` into `dir` as one unit (OutputFolder: check, write, commit).
void write_output_folder(const std::string& dir, const std::vector<OutputFile>& files,
                         bool force = false);

/// Removes every staging folder not yet committed, waiting for a file being written to finish.
/// For a signal-handling thread that then ends the process: nothing half-written is left.
void abandon_output_folders() noexcept;

}  // namespace pericontact
