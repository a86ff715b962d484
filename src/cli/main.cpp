// vochart: the command line. All of it lives in src/cli; this only hands over.
#include <malloc.h>

#include "app.hpp"

int main(int argc, char** argv) {
#ifdef M_TRIM_THRESHOLD
  // A run's history and figures take and free hundreds of megabytes, scenario after scenario.
  // By default glibc returns freed memory to the kernel at once (blocks of 32 MB and more are
  // unmapped, heaps trimmed), and the next scenario faults every page in afresh: keep it.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  return vochart::cli::run(argc, argv);
}
