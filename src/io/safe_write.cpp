#include "vochart/io/safe_write.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <cerrno>

#include "file_ops.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::io {

namespace fs = std::filesystem;
using detail::Fd;
using detail::system_error;

namespace {

void create_folders(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder.string() + ": cannot create folder: " + ec.message());
}

// A new file in `dir` under an unpredictable name: O_EXCL and O_NOFOLLOW, so neither a file nor
// a link planted at the name is ever opened. flock marks it as a live writer's (see
// remove_stale_outputs).
Fd create_temp_file(int dir, const std::string& stem, std::string& name, const std::string& shown) {
  // Long names are cut so that the temporary name stays within NAME_MAX.
  // Appended, not `"." + std::string`: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string prefix = ".";
  prefix.append(stem, 0, 180).append(".tmp-").append(std::to_string(::getpid())).append("-");
  for (int attempt = 0; attempt < 16; ++attempt) {
    name = prefix + detail::random_name(12);
    Fd fd(::openat(dir, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
    if (fd) {
      ::flock(fd.get(), LOCK_EX | LOCK_NB);
      return fd;
    }
    if (errno != EEXIST)
      throw InputError(system_error(shown + ": cannot create a temporary file", errno));
  }
  throw InputError(shown + ": cannot create a temporary file: every name tried exists");
}

void write_all(int fd, std::string_view content, const std::string& shown) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(system_error(shown + ": cannot write", errno));
    content.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

void write_file_atomic(const fs::path& file, std::string_view content) {
  const std::string shown = file.string();
  const std::string name = file.filename().string();
  if (name.empty() || name == "." || name == "..") throw InputError(shown + ": not a file name");
  const fs::path folder = detail::parent_of(file);
  create_folders(folder);
  const Fd dir = detail::open_folder(folder);
  detail::refuse_link(dir.get(), name, shown);
  struct stat st {};
  if (::fstatat(dir.get(), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode)) {
    throw InputError(shown + ": is a folder; cannot replace it with a file");
  }
  std::string temp;
  Fd fd = create_temp_file(dir.get(), name, temp, shown);
  try {
    write_all(fd.get(), content, shown);
    // Data before name: after a crash the file holds the old or the new content, never a torn
    // or empty one. In a staging folder the commit syncs every file at once.
    if (!detail::in_staging(folder)) {
      if (::fsync(fd.get()) != 0) throw InputError(system_error(shown + ": cannot sync", errno));
      detail::fault_point("file-synced");
    }
    if (::close(fd.release()) != 0) throw InputError(system_error(shown + ": cannot write", errno));
    detail::fault_point("file-written");
    if (::renameat(dir.get(), temp.c_str(), dir.get(), name.c_str()) != 0) {
      throw InputError(system_error(shown + ": cannot replace", errno));
    }
  } catch (...) {
    ::unlinkat(dir.get(), temp.c_str(), 0);  // after the message took errno
    throw;
  }
}

fs::path output_folder(const fs::path& root, const std::string& name) {
  fs::path folder = root / name;
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw InputError(folder.string() + ": not a folder name");
  }
  create_folders(root);
  const Fd dir = detail::open_folder(root);
  if (::mkdirat(dir.get(), name.c_str(), 0777) != 0 && errno != EEXIST) {
    throw InputError(system_error(folder.string() + ": cannot create folder", errno));
  }
  detail::refuse_link(dir.get(), name, folder.string());
  struct stat st {};
  if (::fstatat(dir.get(), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISDIR(st.st_mode)) {
    throw InputError(folder.string() + ": exists and is not a folder");
  }
  return folder;
}

void require_replaceable(const fs::path& folder,
                         const std::function<bool(const std::string& name)>& owned) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(folder, ec);
  if (ec || !fs::exists(status)) return;  // missing: nothing to lose
  if (fs::is_symlink(status)) return;     // StagedFolder refuses it and says so
  const std::string advice = ": a run replaces this folder whole; move it or choose another -o";
  if (!fs::is_directory(status)) throw InputError(folder.string() + ": exists and is not a folder");
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = fs::relative(it->path(), folder, ec).generic_string();
    if (!owned(name)) {
      throw InputError(fmt::format("{}: holds '{}', which vochart did not write{}", folder.string(),
                                   name, advice));
    }
  }
  if (ec) throw InputError(system_error(folder.string() + ": cannot list", ec.value()) + advice);
}

}  // namespace vochart::io
