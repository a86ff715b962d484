// StagedFolder: a hidden folder beside the target, made exclusively under an unpredictable name
// and flock()ed while its writer lives, swapped in by one renameat2(RENAME_EXCHANGE).
#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>  // syncfs

#include <cerrno>

#include "file_ops.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/safe_write.hpp"

namespace vochart::io {

namespace fs = std::filesystem;
using detail::Fd;
using detail::system_error;

namespace {

std::string hidden_sibling(const std::string& name, const char* what) {
  // Appended, not `"." + std::string`: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string out = ".";
  out.append(name, 0, 180).append(".").append(what).append("-");
  return out.append(std::to_string(::getpid())).append("-").append(detail::random_name(8));
}

bool exists_in(int dir, const std::string& name) {
  struct stat st {};
  return ::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

void remove_tree(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);  // never follows links
}

// Filesystems without RENAME_EXCHANGE (some network and FUSE ones) answer one of these.
bool exchange_unsupported(int error) {
  return error == EINVAL || error == ENOSYS || error == EOPNOTSUPP;
}

}  // namespace

StagedFolder::StagedFolder(fs::path target) : target_(std::move(target)) {
  const std::string name = target_.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw InputError(target_.string() + ": not a folder name");
  }
  const fs::path parent = detail::parent_of(target_);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string() + ": cannot create folder: " + ec.message());
  const Fd dir = detail::open_folder(parent);
  detail::refuse_link(dir.get(), name, target_.string());
  // mkdirat rather than mkdtemp: mkdtemp's mode 0700 would publish a private folder, and the
  // umask that mkdirat applies cannot be read without changing it for every thread.
  for (int attempt = 0; attempt < 16 && staging_.empty(); ++attempt) {
    const std::string staging = hidden_sibling(name, "staging");
    if (::mkdirat(dir.get(), staging.c_str(), 0777) == 0) {
      staging_ = parent / staging;
    } else if (errno != EEXIST) {
      throw InputError(system_error(target_.string() + ": cannot create a staging folder", errno));
    }
  }
  if (staging_.empty()) throw InputError(target_.string() + ": cannot create a staging folder");
  lock_fd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX | LOCK_NB);
  detail::register_staging(staging_);
}

StagedFolder::~StagedFolder() {
  detail::unregister_staging(staging_);
  if (!committed_) remove_tree(staging_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void StagedFolder::commit() {
  sync();
  publish();
}

void StagedFolder::sync() const {
  // The files were written without an fsync each (write_file_atomic): one sync of the
  // filesystem puts them all on disk before the swap makes them visible.
  if (::syncfs(detail::open_folder(staging_).get()) != 0)
    throw InputError(system_error(target_.string() + ": cannot sync", errno));
  detail::fault_point("folder-synced");
}

void StagedFolder::publish() {
  const fs::path parent = detail::parent_of(target_);
  const std::string name = target_.filename().string();
  const std::string staging = staging_.filename().string();
  const Fd dir = detail::open_folder(parent);
  detail::refuse_link(dir.get(), name, target_.string());
  detail::fault_point("staged");
  const bool had_old = exists_in(dir.get(), name);
  int error = 0;
  if (!detail::two_renames_forced()) {
    const unsigned flags = had_old ? RENAME_EXCHANGE : RENAME_NOREPLACE;
    error =
        ::renameat2(dir.get(), staging.c_str(), dir.get(), name.c_str(), flags) == 0 ? 0 : errno;
    if (error == 0 && had_old) {
      detail::fault_point("swapped");
      remove_tree(parent / staging);  // now the old folder
    }
  }
  if (detail::two_renames_forced() || exchange_unsupported(error)) {
    // Two renames: a kill between them leaves the old folder under its ".old-" name, which the
    // next run in this folder moves back (remove_stale_outputs).
    const std::string old = hidden_sibling(name, "old");
    error = 0;
    if (had_old && ::renameat(dir.get(), name.c_str(), dir.get(), old.c_str()) != 0) error = errno;
    if (error == 0) {
      detail::fault_point("old-moved");
      if (::renameat(dir.get(), staging.c_str(), dir.get(), name.c_str()) != 0) {
        error = errno;
        if (had_old) ::renameat(dir.get(), old.c_str(), dir.get(), name.c_str());  // put it back
      } else if (had_old) {
        remove_tree(parent / old);
      }
    }
  }
  if (error != 0) throw InputError(system_error(target_.string() + ": cannot replace", error));
  committed_ = true;
  ::fsync(dir.get());  // the swap itself survives a crash
}

}  // namespace vochart::io
