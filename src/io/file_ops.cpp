#include "file_ops.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <vector>

#include "vochart/core/errors.hpp"
#include "vochart/io/safe_write.hpp"

namespace vochart::io {

namespace {

std::atomic<testing::FaultHook> g_fault_hook{nullptr};
std::atomic<bool> g_two_renames{false};

bool all_of(std::string_view s, int (*is)(int)) {
  return !s.empty() && std::all_of(s.begin(), s.end(),
                                   [&](char c) { return is(static_cast<unsigned char>(c)) != 0; });
}

// Whether `name` ends in "<marker><digits>-<alnum>" (the writer's pid, then a unique part).
bool ends_with_pid_and_id(std::string_view name, std::string_view marker) {
  const std::size_t at = name.rfind(marker);
  if (at == std::string_view::npos || at == 0) return false;
  const std::string_view rest = name.substr(at + marker.size());
  const std::size_t dash = rest.find('-');
  if (dash == std::string_view::npos) return false;
  return all_of(rest.substr(0, dash), std::isdigit) && all_of(rest.substr(dash + 1), std::isalnum);
}

}  // namespace

namespace testing {
void set_fault_hook(FaultHook hook) { g_fault_hook = hook; }
void force_two_renames(bool on) { g_two_renames = on; }
}  // namespace testing

namespace detail {

Fd& Fd::operator=(Fd&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

namespace {

std::mutex staging_mutex;
std::vector<std::filesystem::path> staging_folders;

}  // namespace

void register_staging(const std::filesystem::path& folder) {
  const std::lock_guard lock(staging_mutex);
  staging_folders.push_back(folder.lexically_normal());
}

void unregister_staging(const std::filesystem::path& folder) {
  const std::lock_guard lock(staging_mutex);
  const auto it =
      std::find(staging_folders.begin(), staging_folders.end(), folder.lexically_normal());
  if (it != staging_folders.end()) staging_folders.erase(it);
}

bool in_staging(const std::filesystem::path& folder) {
  const std::filesystem::path normal = folder.lexically_normal();
  const std::lock_guard lock(staging_mutex);
  for (const std::filesystem::path& staging : staging_folders) {
    if (std::mismatch(staging.begin(), staging.end(), normal.begin(), normal.end()).first ==
        staging.end())
      return true;
  }
  return false;
}

std::string system_error(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

std::string random_name(std::size_t length) {
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string bytes(length, '\0');
  std::size_t got = 0;
  while (got < length) {
    const ssize_t n = ::getrandom(bytes.data() + got, length - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(system_error("cannot draw a random file name", errno));
    got += static_cast<std::size_t>(n);
  }
  for (char& c : bytes) c = kAlphabet[static_cast<unsigned char>(c) % 36];
  return bytes;
}

std::filesystem::path parent_of(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

Fd open_folder(const std::filesystem::path& folder) {
  Fd fd(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!fd) throw InputError(system_error(folder.string() + ": cannot open folder", errno));
  return fd;
}

void refuse_link(int dir, const std::string& name, const std::string& shown) {
  struct stat st {};
  if (::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode)) {
    throw InputError(shown +
                     ": is a symbolic link; vochart does not write through links in its output "
                     "(remove the link or choose another output folder)");
  }
}

long pid_in_name(std::string_view name) {
  for (std::string_view marker : {".tmp-", ".staging-", ".old-", ".partial-"}) {
    const std::size_t at = name.rfind(marker);
    if (at == std::string_view::npos) continue;
    const std::string_view rest = name.substr(at + marker.size());
    const std::string_view digits = rest.substr(0, rest.find('-'));
    if (!all_of(digits, std::isdigit) || digits.size() > 9) return 0;
    return std::stol(std::string(digits));
  }
  return 0;
}

OutputLeftover classify_leftover(std::string_view name) {
  const bool hidden = !name.empty() && name.front() == '.';
  if (hidden && ends_with_pid_and_id(name, ".tmp-")) return OutputLeftover::TempFile;
  if (hidden &&
      (ends_with_pid_and_id(name, ".staging-") || ends_with_pid_and_id(name, ".partial-")))
    return OutputLeftover::StagingFolder;
  if (hidden && ends_with_pid_and_id(name, ".old-")) return OutputLeftover::OldFolder;
  if (!hidden && ends_with_pid_and_id(name, ".tmp-")) return OutputLeftover::LegacyTempFile;
  return OutputLeftover::None;
}

std::string old_folder_stem(std::string_view name) {
  const std::size_t at = name.rfind(".old-");
  return at == std::string_view::npos || at < 1 ? std::string()
                                                : std::string(name.substr(1, at - 1));
}

void fault_point(const char* step) {
  if (const testing::FaultHook hook = g_fault_hook.load()) hook(step);
}

bool two_renames_forced() { return g_two_renames.load(); }

}  // namespace detail

}  // namespace vochart::io
