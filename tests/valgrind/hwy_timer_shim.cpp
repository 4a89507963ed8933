// Preloaded into the valgrind tests only, and only where the CPU lacks RDTSCP (some VMs; see
// tests/valgrind/run): valgrind's emulated CPUID claims RDTSCP there while its decoder refuses
// the instruction, and libhwy (OpenImageIO -> libjxl -> libhwy) executes it in its constructor,
// in TimerResolution(): SIGILL before main. libhwy calls it through its PLT, so this answers
// instead. Nothing in onlab uses the figure.
#include <cstdint>

namespace hwy::platform {

uint64_t TimerResolution() { return 1; }

} // namespace hwy::platform
