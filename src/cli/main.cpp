// vochart: the command line. All of it lives in src/cli; this only hands over, after tuning
// glibc's malloc for runs that take and free hundreds of megabytes and keeping llvmpipe to the
// calling thread.
#include <malloc.h>
#include <sys/auxv.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <string_view>

#include "app.hpp"
#include "vochart/core/sanitizers.hpp"

namespace {

// glibc asks for transparent huge pages for its own heaps only when the tunable
// glibc.malloc.hugetlb=1 is set, and it reads its tunables from the environment at start-up
// alone. A fresh 4 KB page costs this kind of virtual machine more than the work done in it
// (the big buffers ask for huge pages themselves, core/huge_pages.hpp), so vochart starts itself
// once more with the tunable added: a report of scenario 1 took 0.21 s instead of 0.27 s, the
// default job 0.13 s less CPU; the restart costs about 7 ms. It happens once: not when
// GLIBC_TUNABLES names the tunable already (the user's choice, or the restart), not for a
// set-user-ID start (glibc would drop the tunable, and the restart would repeat), not when the
// program was started through the dynamic loader (/proc/self/exe is the loader then), not
// under a sanitizer's malloc, and not under valgrind (which follows no exec unless told, so the
// run would leave it). Where the restart fails, the run goes on as it is.
void restart_with_huge_page_heaps(char** argv) {
#if defined(__GLIBC__)
  if (vochart::kSanitizerMalloc || ::getauxval(AT_SECURE) != 0 || ::getauxval(AT_BASE) == 0) return;
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::string_view(preload).find("vgpreload") != std::string_view::npos)
    return;
  constexpr std::string_view kTunable = "glibc.malloc.hugetlb";
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current != nullptr && std::string_view(current).find(kTunable) != std::string_view::npos)
    return;
  const std::string before = current != nullptr ? current : "";
  std::string tunables = std::string(kTunable) + "=1";
  if (!before.empty()) tunables.append(":").append(before);
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  if (current != nullptr) {
    ::setenv("GLIBC_TUNABLES", before.c_str(), 1);
  } else {
    ::unsetenv("GLIBC_TUNABLES");
  }
#else
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  restart_with_huge_page_heaps(argv);
  // The 3D view is one job among a scenario's artifacts, and vochart's workers already fill the
  // cores: llvmpipe's own rasterizer threads (one per core by default) only add hand-overs and
  // contention. Rasterizing on the calling thread gives the same pixels for 20 % less CPU per
  // view. Set before any thread starts (setenv is not thread-safe); a user's value is kept.
  ::setenv("LP_NUM_THREADS", "0", 0);
#ifdef M_TRIM_THRESHOLD
  // By default glibc returns freed memory to the kernel at once (blocks of 32 MB and more are
  // unmapped, heaps trimmed), and the next scenario faults every page in afresh: keep it.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // A worker thread's heap takes huge-page advice only when glibc maps it, not when it grows it
  // 128 KB at a time: the 3D view's 40 MB inside Mesa and a run's small allocations cost a 4 KB
  // fault each. Heaps mapped 64 MB at a time (glibc's largest) take the advice whole.
  mallopt(M_TOP_PAD, 64 << 20);
#endif
  return vochart::cli::run(argc, argv);
}
