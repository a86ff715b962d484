#pragma once
// POSIX pieces of the safe writes, private to io/: descriptors that close themselves, errno
// captured where it is set, unpredictable names, and the names stale-output cleanup recognises.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace vochart::io::detail {

/// A file descriptor closed on destruction.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_;
};

/// "<what>: <strerror(error)>", for an errno saved before any cleanup could change it.
std::string system_error(const std::string& what, int error);

/// `length` characters of [a-z0-9] from the kernel's random source.
std::string random_name(std::size_t length);

/// The folder to open for `path`'s parent ("." for a bare name).
std::filesystem::path parent_of(const std::filesystem::path& path);

/// Opens a folder (following links: the caller's own paths may be links). Throws InputError.
Fd open_folder(const std::filesystem::path& folder);

/// Throws InputError when `name` in `dir` is a symbolic link (`shown` names it in the message).
void refuse_link(int dir, const std::string& name, const std::string& shown);

/// Staging folders whose files are synced together when the folder is committed (one syncfs
/// instead of an fsync per file): while registered, write_file_atomic skips the fsync of a file
/// in one of them or below. Thread-safe.
void register_staging(const std::filesystem::path& folder);
void unregister_staging(const std::filesystem::path& folder);
bool in_staging(const std::filesystem::path& folder);

/// The pid written in a staging or temporary name ("…-<pid>-…"), or 0.
long pid_in_name(std::string_view name);

/// Hidden names the safe writes make: ".<stem>.tmp-<random>" (files), ".<stem>.staging-<pid>-
/// <random>" and ".<stem>.old-<pid>-<random>" (folders), and 0.1's ".<stem>.partial-<pid>-<n>"
/// folders and "<file>.tmp-<pid>-<n>" files.
enum class OutputLeftover { None, TempFile, StagingFolder, OldFolder, LegacyTempFile };
OutputLeftover classify_leftover(std::string_view name);
/// For an ".<stem>.old-…" name, the stem.
std::string old_folder_stem(std::string_view name);

/// Calls the fault hook for `step`, if a test set one.
void fault_point(const char* step);
bool two_renames_forced();

}  // namespace vochart::io::detail
