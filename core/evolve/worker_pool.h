#pragma once
// A fixed set of worker threads that run the tasks of one parallel loop at a time (the engine's offspring). The
// calling thread works too, so a pool of size 1 starts no thread. Results must not depend on which thread ran a task:
// each task writes only its own slot.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stylevo {

class WorkerPool {
public:
  explicit WorkerPool(int threads); // threads >= 1 (values below are taken as 1)
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(helpers_.size()) + 1; }

  // Runs task(i) once for every i in [0, count), in increasing order of start, and returns when all have finished.
  // When a task throws, the tasks not yet started are skipped and the first exception is rethrown here. Not
  // reentrant: one run at a time (the engine's runner thread).
  void run(int count, const std::function<void(int)>& task);

private:
  void helperLoop();
  void work(); // takes indices of the current job until none is left

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  int next_ = 0;        // next index to start (under mutex_)
  int busy_ = 0;        // helpers inside the current job
  long long epoch_ = 0; // incremented per job
  bool quit_ = false;
  std::exception_ptr error_;
};

} // namespace stylevo
