// vochart: the command line. All of it lives in src/cli; this only hands over, after tuning
// glibc's malloc for runs that take and free hundreds of megabytes.
#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <string_view>

#include "app.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define VOCHART_OWN_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VOCHART_OWN_MALLOC 0
#endif
#endif
#ifndef VOCHART_OWN_MALLOC
#define VOCHART_OWN_MALLOC 1
#endif

namespace {

// glibc asks for transparent huge pages for its own heaps only when the tunable
// glibc.malloc.hugetlb=1 is set, and it reads its tunables from the environment at start-up
// alone. A fresh 4 KB page costs this kind of virtual machine more than the work done in it
// (the big buffers ask for huge pages themselves, core/huge_pages.hpp), so vochart starts itself
// once more with the tunable added: a report of scenario 1 took 0.20 s instead of 0.27 s, the
// default job 3.03 s instead of 3.10 s; the restart costs about 5 ms. A GLIBC_TUNABLES that
// names the tunable already (the user's choice, or the restart) is left alone, so it happens
// once; where the restart fails, the run goes on as it is.
void restart_with_huge_page_heaps(char** argv) {
#if defined(__GLIBC__) && VOCHART_OWN_MALLOC
  constexpr std::string_view kTunable = "glibc.malloc.hugetlb";
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current != nullptr && std::string_view(current).find(kTunable) != std::string_view::npos)
    return;
  const std::string before = current != nullptr ? current : "";
  std::string tunables = before;
  if (!tunables.empty()) tunables += ':';
  tunables.append(kTunable).append("=1");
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
#ifdef M_TRIM_THRESHOLD
  // By default glibc returns freed memory to the kernel at once (blocks of 32 MB and more are
  // unmapped, heaps trimmed), and the next scenario faults every page in afresh: keep it.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  return vochart::cli::run(argc, argv);
}
