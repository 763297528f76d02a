#include "app/gui/job_scheduler.h"

#include <exception>
#include <iostream>

namespace stylevo::gui {

struct JobScheduler::Job {
  std::string label;
  CancelToken token;
  std::thread thread;
  std::atomic<bool> done{false};
  Apply apply;           // written by the worker before `done`
  std::string error;     // idem
  bool hasError = false; // idem

  void join() {
    if (thread.joinable()) thread.join();
  }
};

JobScheduler::JobScheduler(std::function<void(const std::string&)> onError) : onError_(std::move(onError)) {}

JobScheduler::~JobScheduler() {
  cancelAll();
  for (auto& [name, lane] : lanes_)
    if (lane.job) lane.job->join();
  for (auto& job : cancelled_) job->join();
}

void JobScheduler::reportError(const std::string& text) {
  if (onError_)
    onError_(text);
  else
    std::cerr << "error: " << text << "\n";
}

void JobScheduler::submit(const std::string& lane, std::string label, Start start, Running running,
                          std::vector<std::string> after) {
  Lane& l = lanes_[lane];
  l.hasPending = true;
  l.pendingLabel = std::move(label);
  l.pending = std::move(start);
  l.after = std::move(after);
  if (running == Running::Cancel && l.job && !l.job->done.load()) {
    *l.job->token.flag_ = true;
    cancelled_.push_back(std::move(l.job));
    l.job.reset();
  }
}

void JobScheduler::cancel(const std::string& lane) {
  auto it = lanes_.find(lane);
  if (it == lanes_.end()) return;
  Lane& l = it->second;
  l.hasPending = false;
  l.pending = nullptr;
  if (l.job) {
    *l.job->token.flag_ = true;
    cancelled_.push_back(std::move(l.job));
    l.job.reset();
  }
}

void JobScheduler::cancelAll() {
  for (auto& [name, lane] : lanes_) {
    (void)lane;
    cancel(name);
  }
}

int JobScheduler::poll() {
  int applied = 0;
  // Finished jobs first, so a request started below sees their results.
  for (auto& [name, lane] : lanes_) {
    if (!lane.job || !lane.job->done.load(std::memory_order_acquire)) continue;
    std::shared_ptr<Job> job = std::move(lane.job);
    lane.job.reset();
    job->join();
    if (job->hasError) {
      reportError(job->error);
      continue;
    }
    if (job->token.cancelled() || !job->apply) continue;
    try {
      job->apply();
      ++applied;
    } catch (const std::exception& e) {
      reportError(e.what());
    }
  }
  // Joined cancelled jobs are dropped once they return.
  for (size_t i = 0; i < cancelled_.size();) {
    if (cancelled_[i]->done.load(std::memory_order_acquire)) {
      cancelled_[i]->join();
      cancelled_.erase(cancelled_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  // Then pending requests whose lane and prerequisites are idle. (Applying above may have queued new ones.)
  for (auto& [name, lane] : lanes_) {
    if (!lane.hasPending || lane.job) continue;
    bool blocked = false;
    for (const std::string& other : lane.after) {
      auto it = lanes_.find(other);
      if (it != lanes_.end() && !idle(it->second)) blocked = true;
    }
    if (blocked) continue;
    Start start = std::move(lane.pending);
    lane.pending = nullptr;
    lane.hasPending = false;
    Work work;
    try {
      work = start ? start() : Work();
    } catch (const std::exception& e) {
      reportError(e.what());
      continue;
    }
    if (!work) continue;
    auto job = std::make_shared<Job>();
    job->label = lane.pendingLabel;
    Job* raw = job.get();
    job->thread = std::thread([raw, work = std::move(work)] {
      try {
        raw->apply = work(raw->token);
      } catch (const std::exception& e) {
        raw->error = e.what();
        raw->hasError = true;
      } catch (...) {
        raw->error = raw->label + ": unknown error";
        raw->hasError = true;
      }
      raw->done.store(true, std::memory_order_release);
    });
    lane.job = std::move(job);
  }
  return applied;
}

bool JobScheduler::busy() const {
  for (const auto& [name, lane] : lanes_)
    if (!idle(lane)) return true;
  return false;
}

bool JobScheduler::busy(const std::string& lane) const {
  auto it = lanes_.find(lane);
  return it != lanes_.end() && !idle(it->second);
}

bool JobScheduler::running(const std::string& lane) const {
  auto it = lanes_.find(lane);
  return it != lanes_.end() && it->second.job != nullptr;
}

std::string JobScheduler::label(const std::string& lane) const {
  auto it = lanes_.find(lane);
  return it != lanes_.end() && it->second.job ? it->second.job->label : std::string();
}

std::vector<std::string> JobScheduler::runningLabels() const {
  std::vector<std::string> out;
  for (const auto& [name, lane] : lanes_)
    if (lane.job) out.push_back(lane.job->label);
  return out;
}

} // namespace stylevo::gui
