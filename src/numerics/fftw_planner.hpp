#pragma once
/// FFTW's planner is not thread-safe: every plan of the library is made under this lock.
///
/// Measured plans are remembered across processes as FFTW wisdom in the user's cache folder,
/// $XDG_CACHE_HOME/pericontact/fftw-wisdom (~/.cache when XDG_CACHE_HOME is not set): the first
/// solve on a grid measures its transforms, later runs find the plans at once. A missing,
/// unreadable or foreign file is ignored; PERICONTACT_FFTW_WISDOM=off turns the cache off.
#include <mutex>
#include <string>

namespace pericontact {
std::mutex& fftw_planner_mutex();

/// With the planner lock held, before any plan of the library: sets FFTW up for threads and
/// reads the wisdom file, once per process. (The wisdom's header records the planner's set of
/// algorithms, which fftw_init_threads() extends: a plan made before it would leave the
/// planner unable to read, and then overwrite, the files of every other run.)
void prepare_fftw_planner();
/// With the planner lock held: writes the wisdom back if planning added to it. Two processes
/// may write at once: each merges what the file holds, writes a file of its own beside it and
/// renames it into place, so the file is always whole. Failures are ignored (a cache).
void save_fftw_wisdom();
/// The wisdom file's path, empty where the cache is off or no folder is known.
std::string fftw_wisdom_path();
}  // namespace pericontact
