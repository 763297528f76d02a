#pragma once
// CPU time of the calling thread (s), for per-stage timings that stay meaningful on a loaded machine (wall time
// counts the time other processes hold the core).
#include <ctime>

namespace stylevo {

inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Seconds since construction or the last lap() call.
class CpuLap {
public:
  CpuLap() : last_(threadCpuSeconds()) {}
  double lap() {
    const double now = threadCpuSeconds();
    const double d = now - last_;
    last_ = now;
    return d;
  }

private:
  double last_;
};

} // namespace stylevo
