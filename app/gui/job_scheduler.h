#pragma once
// Background jobs of the app, in named lanes (body, field, design, preview, operator, ...). Each lane runs at most
// one job at a time and keeps at most one pending request: a newer request replaces the pending one (newest wins),
// and may also cancel the running one. A request is a `Start` function called on the UI thread when the lane is
// free, so it captures the state of that moment (the workspace then current, the newest slider values) rather
// than the state when it was asked for; it returns the `Work` to run on a worker thread, which in turn returns
// the `Apply` step that runs back on the UI thread in `poll()`.
//
// A lane can wait for others (`after`): its pending request starts only once those lanes are idle (the field
// waits for the body being built). Nothing here blocks the UI thread: `poll()` only looks at finished jobs.
// The destructor cancels everything and joins the workers (jobs hold only shared, immutable inputs).
//
// GL-free; the UI thread is whichever thread calls submit() / poll() (always the same one).
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace stylevo::gui {

// Set when a job's result is no longer wanted; long jobs check it between steps and may stop early (their Apply
// is dropped either way).
class CancelToken {
public:
  bool cancelled() const { return flag_->load(std::memory_order_relaxed); }
  // The flag itself (for core's StopToken); lives as long as the job.
  const std::atomic<bool>* flag() const { return flag_.get(); }

private:
  friend class JobScheduler;
  std::shared_ptr<std::atomic<bool>> flag_ = std::make_shared<std::atomic<bool>>(false);
};

class JobScheduler {
public:
  using Apply = std::function<void()>;
  using Work = std::function<Apply(const CancelToken&)>;
  using Start = std::function<Work()>; // may return an empty Work: nothing to do after all

  // What a request does to a job already running in its lane.
  enum class Running {
    Keep,  // let it finish (and apply); the request runs after it
    Cancel // cancel it (its Apply is dropped); the request runs as soon as the worker returns
  };
  // `onError` (UI thread) receives the message of an exception thrown by Start, Work or Apply.
  explicit JobScheduler(std::function<void(const std::string&)> onError = {});
  ~JobScheduler();
  JobScheduler(const JobScheduler&) = delete;
  JobScheduler& operator=(const JobScheduler&) = delete;

  // Queues a request in `lane` (replacing a pending one); it starts in a later poll() once the lane and every
  // lane in `after` are idle. `label` is shown while it runs.
  void submit(const std::string& lane, std::string label, Start start, Running running = Running::Keep,
              std::vector<std::string> after = {});
  // Drops the pending request of `lane` and cancels its running job.
  void cancel(const std::string& lane);
  void cancelAll();

  // UI thread, once a frame: applies finished jobs (in lane order), then starts pending requests. Never blocks.
  // Returns the number of jobs applied.
  int poll();

  // The one busy test: anything running or pending (in `lane`, or in any lane).
  bool busy() const;
  bool busy(const std::string& lane) const;
  bool running(const std::string& lane) const;
  // Label of the job running in `lane` ("" when idle).
  std::string label(const std::string& lane) const;
  // Labels of all running jobs.
  std::vector<std::string> runningLabels() const;

private:
  struct Job; // one worker: its thread, token, result
  struct Lane {
    std::shared_ptr<Job> job; // running (or finished, not yet applied)
    bool hasPending = false;
    std::string pendingLabel;
    Start pending;
    std::vector<std::string> after;
  };
  bool idle(const Lane& lane) const { return !lane.job && !lane.hasPending; }
  void reportError(const std::string& text);

  std::function<void(const std::string&)> onError_;
  std::map<std::string, Lane> lanes_;
  std::vector<std::shared_ptr<Job>> cancelled_; // cancelled jobs still running: joined when they finish
};

} // namespace stylevo::gui
