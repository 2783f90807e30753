#include "pericontact/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "pericontact/error.hpp"
#include "pericontact/version.hpp"

namespace pericontact {
namespace {

namespace fs = std::filesystem;

/// The staging folders not yet committed, and the lock that keeps a write, a commit and their
/// abandonment (on a signal) apart.
std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::set<std::string>& registry() {
  static std::set<std::string> staging;
  return staging;
}

std::string unique_suffix() {
  static std::mt19937_64 generator{std::random_device{}()};
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  char text[40];
  std::snprintf(text, sizeof text, "%d-%016llx", static_cast<int>(::getpid()),
                static_cast<unsigned long long>(generator()));
  return text;
}

std::string system_error(int code) { return std::strerror(code); }

/// The paths (relative, '/'-separated) a manifest lists; empty without one.
std::set<std::string> manifest_of(const fs::path& dir) {
  std::set<std::string> out;
  std::ifstream in(dir / kOutputManifest);
  if (!in) return out;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& name : j.at("files")) out.insert(name.get<std::string>());
  } catch (const std::exception&) {
    out.clear();  // not a manifest of ours: every file counts as foreign
  }
  return out;
}

/// Files and folders under `dir` that its manifest does not list (a folder is listed where a
/// listed file lies in it).
std::vector<std::string> foreign_entries(const fs::path& dir) {
  const std::set<std::string> listed = manifest_of(dir);
  std::vector<std::string> foreign;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(dir, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const std::string name = fs::relative(it->path(), dir, error).generic_string();
    if (name == kOutputManifest) continue;
    if (listed.count(name) != 0 && !it->is_directory()) continue;  // a listed file, as written
    const bool folder_of_listed =
        it->is_directory() && std::any_of(listed.begin(), listed.end(), [&](const std::string& f) {
          return f.rfind(name + "/", 0) == 0;
        });
    if (folder_of_listed) continue;
    foreign.push_back(name);
    if (it->is_directory()) it.disable_recursion_pending();
  }
  return foreign;
}

/// A few of `names` for a message: the first three and how many more.
std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < std::min<std::size_t>(names.size(), 3); ++k)
    out += (k > 0 ? ", " : "") + names[k];
  if (names.size() > 3) out += " and " + std::to_string(names.size() - 3) + " more";
  return out;
}

/// Writes `content` to `path` with the system's own error on failure (a full disk says so).
/// Buffered writes to a file descriptor; errors throw naming the path and the system's reason.
class FileSink : public ByteSink {
 public:
  using ByteSink::write;
  /// Writes `path`; errors name `shown` (the file's place in the finished folder).
  FileSink(const fs::path& path, const fs::path& shown) : path_(shown) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) fail(errno);
    buffer_.reserve(kBuffer);
  }
  ~FileSink() override {
    if (fd_ >= 0) ::close(fd_);
  }
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  void write(const void* data, std::size_t bytes) override {
    const char* at = static_cast<const char*>(data);
    if (buffer_.size() + bytes > kBuffer) flush();
    if (bytes >= kBuffer) {
      put(at, bytes);
    } else {
      buffer_.insert(buffer_.end(), at, at + bytes);
    }
  }
  void close() {
    flush();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
  }

 private:
  static constexpr std::size_t kBuffer = std::size_t{1} << 20;
  [[noreturn]] void fail(int code) {
    throw std::runtime_error("cannot write " + path_.string() + ": " + system_error(code));
  }
  void flush() {
    put(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  void put(const char* data, std::size_t bytes) {
    std::size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::write(fd_, data + done, bytes - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail(errno);
      }
      done += static_cast<std::size_t>(n);
    }
  }
  fs::path path_;
  int fd_ = -1;
  std::vector<char> buffer_;
};

void write_file(const fs::path& path, const OutputFile& file, const fs::path& shown) {
  FileSink sink(path, shown);
  if (file.stream)
    file.stream(sink);
  else
    sink.write(file.content);
  sink.close();
}

void write_file(const fs::path& path, const std::string& content, const fs::path& shown) {
  write_file(path, OutputFile{"", content}, shown);
}

}  // namespace

std::string OutputFolder::resolve(const std::string& dir) {
  const std::string key = "output";
  if (dir.empty()) throw InputError(key, "\"\"", "a folder name");
  std::error_code error;
  const fs::path absolute = fs::absolute(fs::path(dir), error);
  // Symbolic links and ".." resolved through the file system as far as the path exists, the
  // rest lexically: "missing/../x" is x, "link/../x" is x beside the link's target. The check
  // and the commit both take this one path.
  fs::path target = error ? fs::path() : fs::weakly_canonical(absolute, error);
  if (error || target.empty())
    throw InputError(
        key, dir,
        "cannot be resolved (" + error.message() + "): give a folder that can be created");
  // A link to nothing on the way (where the resolution stopped) is no folder to create, nor at
  // the end one to replace.
  fs::path walked;
  for (const fs::path& part : target) {
    walked /= part;
    if (fs::is_symlink(fs::symlink_status(walked, error)) && !fs::exists(walked, error))
      throw InputError(key, dir,
                       walked.string() + " is a symbolic link to " +
                           fs::read_symlink(walked, error).string() +
                           ", which does not exist: create the folder it points to, or give "
                           "another folder");
  }
  if (target.filename().empty()) target = target.parent_path();  // "dir/" names dir
  return target.string();
}

void OutputFolder::check(const std::string& dir, bool force) {
  check_resolved(dir, resolve(dir), force, false);
}

void OutputFolder::check_resolved(const std::string& dir, const std::string& resolved, bool force,
                                  bool at_commit) {
  const std::string key = "output";
  // The resolved folder is named where it is not the one the path reads as.
  std::error_code ignored;
  fs::path literal = fs::absolute(fs::path(dir), ignored).lexically_normal();
  if (literal.filename().empty()) literal = literal.parent_path();
  const bool plain = literal == fs::path(resolved);
  const fs::path target(resolved);
  std::error_code error;
  if (!fs::exists(target, error)) return;
  if (!fs::is_directory(target, error))
    throw InputError(key, dir, "is a file, not a folder: give a folder for the results");
  // The current folder or one above it cannot be replaced.
  const fs::path here = fs::weakly_canonical(fs::current_path(error), error);
  const auto [end, rest] = std::mismatch(target.begin(), target.end(), here.begin(), here.end());
  if (end == target.end())
    throw InputError(key, dir,
                     (plain ? std::string("is") : "names " + resolved + ",") +
                         " the current folder or one above it: give a folder of the run's own "
                         "(a run's folder is replaced whole)");
  if (force) return;
  const std::vector<std::string> foreign = foreign_entries(target);
  if (foreign.empty()) return;
  const std::string names = listed(foreign);
  const std::string which = plain ? "" : "names " + resolved + ", which ";
  throw InputError(
      key, dir,
      which + (at_commit
                   ? "gained files pericontact did not write while the run computed (" + names +
                         "); they are kept and the results were not written: move them "
                         "away and run again, or give another folder"
                   : "holds files pericontact did not write (" + names +
                         "); a run replaces its folder whole: give another folder, move "
                         "them away, or pass --force to replace the folder with them"));
}

OutputFolder::OutputFolder(std::string dir, bool force)
    : dir_(std::move(dir)), target_(resolve(dir_)), force_(force) {
  check_resolved(dir_, target_, force_, false);
  const fs::path target(target_);
  const fs::path parent = target.parent_path();
  std::error_code error;
  // The folders made for the staging folder go again if nothing is committed.
  for (fs::path p = parent; !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    created_.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, error);
  if (error)
    throw std::runtime_error("cannot create the output folder's parent " + parent.string() + ": " +
                             error.message());
  staging_ = (parent / ("." + target.filename().string() + ".tmp-" + unique_suffix())).string();
  const std::lock_guard<std::mutex> lock(registry_mutex());
  if (::mkdir(staging_.c_str(), 0755) != 0)
    throw std::runtime_error("cannot create " + staging_ + ": " + system_error(errno));
  registry().insert(staging_);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  registry().erase(staging_);
  for (const std::string& folder : created_) fs::remove(folder, ignored);  // only if empty
}

std::string OutputFile::bytes() const {
  if (!stream) return content;
  StringSink sink;
  stream(sink);
  return std::move(sink.text);
}

void OutputFolder::write(const std::string& name, const std::string& content) {
  write(name, OutputFile{name, content});
}

void OutputFolder::write(const std::string& name, const OutputFile& file) {
  if (committed_) throw std::logic_error("OutputFolder::write after commit");
  const fs::path relative = fs::path(name).lexically_normal();
  if (relative.empty() || relative.is_absolute() || *relative.begin() == "..")
    throw std::invalid_argument("an output file's name must stay inside the folder: " + name);
  const std::lock_guard<std::mutex> lock(registry_mutex());
  if (registry().count(staging_) == 0)
    throw std::runtime_error("the output was abandoned (the run is being stopped)");
  const fs::path path = fs::path(staging_) / relative;
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (error)
    throw std::runtime_error("cannot create " + path.parent_path().string() + ": " +
                             error.message());
  try {
    write_file(path, file, fs::path(target_) / relative);
  } catch (...) {
    fs::remove(path, error);  // no half-written file stays, listed or not
    throw;
  }
  written_.push_back(relative.generic_string());
}

void OutputFolder::discard(const std::string& prefix) {
  const fs::path relative = fs::path(prefix).lexically_normal();
  if (relative.empty() || relative == "." || relative.is_absolute() || *relative.begin() == "..")
    throw std::invalid_argument("OutputFolder::discard: not a sub-folder: " + prefix);
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::error_code error;
  fs::remove_all(fs::path(staging_) / relative, error);
  // the folders above it that held nothing else (a family of several listed keys nests them)
  for (fs::path up = relative.parent_path(); !up.empty(); up = up.parent_path())
    if (!fs::remove(fs::path(staging_) / up, error)) break;  // not empty (or gone): stop
  const std::string inside = relative.generic_string() + "/";
  written_.erase(std::remove_if(written_.begin(), written_.end(),
                                [&](const std::string& f) { return f.rfind(inside, 0) == 0; }),
                 written_.end());
}

void OutputFolder::write(const std::vector<OutputFile>& files) {
  for (const OutputFile& file : files) write(file.name, file);
}

void OutputFolder::commit() {
  if (committed_) return;
  nlohmann::json manifest = {{"written_by", std::string("pericontact ") + version},
                             {"files", written_}};
  const std::lock_guard<std::mutex> lock(registry_mutex());
  if (registry().count(staging_) == 0)
    throw std::runtime_error("the output was abandoned (the run is being stopped)");
  write_file(fs::path(staging_) / kOutputManifest,
             manifest.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
             fs::path(target_) / kOutputManifest);
  // The folder is checked again under the same rule: files put there while the run computed
  // are the user's.
  check_resolved(dir_, target_, force_, true);
  const fs::path target(target_);
  std::error_code error;
  if (fs::exists(target, error)) {
    // What was swapped out is checked once more: a file put there between the check above and
    // the swap is the user's, and the old folder goes back.
    const auto put_back_if_foreign = [&](const fs::path& swapped_out, const auto& undo) {
      if (force_) return;
      const std::vector<std::string> foreign = foreign_entries(swapped_out);
      if (foreign.empty()) return;
      undo();
      throw InputError("output", dir_,
                       "gained files pericontact did not write while the run was being written (" +
                           listed(foreign) +
                           "); they are kept and the results were not written: move them away "
                           "and run again, or give another folder");
    };
    // Atomic exchange where the file system has it; else two renames with a way back.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      put_back_if_foreign(fs::path(staging_), [&] {
        ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE);
      });
    } else {
      const std::string old = staging_ + ".old";
      if (::rename(target.c_str(), old.c_str()) != 0)
        throw std::runtime_error("cannot replace " + target.string() + ": " + system_error(errno));
      put_back_if_foreign(fs::path(old), [&] { ::rename(old.c_str(), target.c_str()); });
      if (::rename(staging_.c_str(), target.c_str()) != 0) {
        const int code = errno;
        ::rename(old.c_str(), target.c_str());
        throw std::runtime_error("cannot replace " + target.string() + ": " + system_error(code));
      }
      fs::remove_all(old, error);
    }
    fs::remove_all(staging_, error);  // the previous run's files, now in the staging place
  } else if (::rename(staging_.c_str(), target.c_str()) != 0) {
    throw std::runtime_error("cannot create " + target.string() + ": " + system_error(errno));
  }
  registry().erase(staging_);
  committed_ = true;
}

void write_output_folder(const std::string& dir, const std::vector<OutputFile>& files, bool force) {
  OutputFolder out(dir, force);
  out.write(files);
  out.commit();
}

void abandon_output_folders() noexcept {
  try {
    const std::lock_guard<std::mutex> lock(registry_mutex());
    std::error_code ignored;
    for (const std::string& staging : registry()) fs::remove_all(staging, ignored);
    registry().clear();
  } catch (...) {
  }
}

}  // namespace pericontact
