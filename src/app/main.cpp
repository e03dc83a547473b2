#include "app/Cli.h"

#include <cstdlib>   // (defines __GLIBC__ on glibc)
#ifdef __GLIBC__
#include <malloc.h>
#endif

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Keep freed heap memory for the next case of a sweep or suite instead of giving it back to the
  // system and faulting it in again: each case's time series are a few MB, allocated and freed
  // per case. 81-speed rocking sweep, --jobs 1: 139,627 minor page faults and 0.86 s of system
  // time without, 2,626 and 0.02 s with; wall 6.05 -> 4.45 s; peak memory 22 -> 24 MB
  // (docs/performance.md "Where issue 16 stands after the third pass"). glibc only; the library
  // leaves the allocator of its host program (Python) alone.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
  return railcar::app::runCli(argc, argv);
}
