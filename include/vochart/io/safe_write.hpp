#pragma once
// Writing outputs so that a reader never sees half of them and nothing lands outside the output
// folder (README "Safe writes"):
// - every file is written to a temporary file created exclusively (O_CREAT|O_EXCL|O_NOFOLLOW)
//   under an unpredictable name in the destination's folder, fsynced, then renamed into place;
// - a symbolic link at a destination file, or at a folder vochart makes inside the output
//   folder, is refused, never written through;
// - a scenario's folder is staged beside its target and swapped in whole by one
//   renameat2(RENAME_EXCHANGE) (two renames where the filesystem refuses the exchange);
// - staging folders and temporary files carry the writer's pid and are flock()ed while alive, so
//   the next run in the folder removes what dead runs left;
// - an output folder is locked (flock on the folder) for the whole run: a second run waits.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace vochart::io {

/// Writes `content` to `file` atomically (see above), creating missing folders. Throws
/// InputError naming the file and the system's reason.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);

/// `root / name` as a real folder, created when missing. Throws InputError when it is a symbolic
/// link or not a folder, or cannot be made; `name` must be one path component.
std::filesystem::path output_folder(const std::filesystem::path& root, const std::string& name);

/// Throws InputError unless `folder` is missing, or a real folder whose every entry `owned`
/// accepts (a name the run would write there itself; a subfolder's entries are asked by
/// "sub/name"): a run that replaces the folder whole must not delete what it did not write.
void require_replaceable(const std::filesystem::path& folder,
                         const std::function<bool(const std::string& name)>& owned);

/// An output folder that replaces an existing one only when complete: files go into a hidden
/// staging folder beside it, and commit() swaps it into place; destroyed uncommitted, the
/// staging folder is removed and the old folder is untouched.
class StagedFolder {
 public:
  /// Throws InputError when `target` is a symbolic link or the staging folder cannot be made.
  explicit StagedFolder(std::filesystem::path target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write.
  const std::filesystem::path& path() const { return staging_; }
  /// sync(), then publish().
  void commit();
  /// Puts the files written so far on disk: one sync of the staging folder's filesystem.
  void sync() const;
  /// Moves the staging folder to the target, replacing what was there, and syncs the parent.
  /// Files not yet synced may be lost in a crash: call after sync().
  void publish();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  int lock_fd_ = -1;  ///< flock on the staging folder: alive while held
  bool committed_ = false;
};

/// The lock of an output folder (flock on the folder itself, so no lock file is left), held
/// while it lives; the folder is created when missing. A second holder (another process, or
/// another lock object) waits, after `on_wait` is told. Where the filesystem cannot flock a
/// folder, the run goes on unlocked. Once held, what dead runs left in the folder is removed
/// (remove_stale_outputs).
class OutputLock {
 public:
  using Notice = std::function<void(const std::string& message)>;
  /// The default notice writes one line to stderr.
  explicit OutputLock(const std::filesystem::path& folder, const Notice& on_wait = {});
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

/// Removes staging folders and temporary files of writers that are gone, in `folder` and two
/// levels of real subfolders below it: those whose flock can be taken (or, where the filesystem
/// has no flock on folders, whose pid is not running). A fallback swap's old folder is moved back
/// when its target is missing. Returns how many entries it removed or restored.
std::size_t remove_stale_outputs(const std::filesystem::path& folder);

/// Fault injection for tests: `hook` is called with the name of each step ("file-written",
/// "staged", "old-moved", "swapped") before it completes, so a test can end the process there.
/// `force_two_renames` makes commit() use the fallback of filesystems without RENAME_EXCHANGE.
namespace testing {
using FaultHook = void (*)(const char* step);
void set_fault_hook(FaultHook hook);
void force_two_renames(bool on);
}  // namespace testing

}  // namespace vochart::io
