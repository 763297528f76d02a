// JobScheduler (app/gui/job_scheduler.h): lanes, newest-wins pending requests, cancellation, prerequisites, errors,
// and poll() never waiting for a running job.
#include "app/gui/job_scheduler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using stylevo::gui::CancelToken;
using stylevo::gui::JobScheduler;

// A latch the test opens to let a job finish.
struct Gate {
  std::mutex m;
  std::condition_variable cv;
  bool open = false;
  void release() {
    std::lock_guard<std::mutex> lock(m);
    open = true;
    cv.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [this] { return open; });
  }
};

// Polls until nothing is busy (bounded so a bug fails instead of hanging).
void drain(JobScheduler& jobs) {
  for (int i = 0; i < 20000 && jobs.busy(); ++i) {
    jobs.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  jobs.poll();
  ASSERT_FALSE(jobs.busy());
}

// A request whose Work returns `value` into `out` (applied on the polling thread).
JobScheduler::Start produce(std::vector<int>& out, int value, Gate* gate = nullptr) {
  return [&out, value, gate]() -> JobScheduler::Work {
    return [&out, value, gate](const CancelToken&) -> JobScheduler::Apply {
      if (gate) gate->wait();
      return [&out, value] { out.push_back(value); };
    };
  };
}

TEST(JobScheduler, AppliesOnThePollingThreadAndIsIdleAfterwards) {
  JobScheduler jobs;
  std::vector<int> out;
  EXPECT_FALSE(jobs.busy());
  std::thread::id applied;
  jobs.submit("a", "job a", [&]() -> JobScheduler::Work {
    return [&](const CancelToken&) -> JobScheduler::Apply {
      return [&] { applied = std::this_thread::get_id(), out.push_back(1); };
    };
  });
  EXPECT_TRUE(jobs.busy());
  EXPECT_TRUE(jobs.busy("a"));
  EXPECT_FALSE(jobs.busy("b"));
  drain(jobs);
  EXPECT_EQ(out, std::vector<int>{1});
  EXPECT_EQ(applied, std::this_thread::get_id());
}

TEST(JobScheduler, PollDoesNotWaitForARunningJobAndNewestPendingWins) {
  JobScheduler jobs;
  std::vector<int> out;
  Gate gate;
  jobs.submit("a", "first", produce(out, 1, &gate));
  jobs.poll(); // starts the first job, which blocks on the gate
  EXPECT_TRUE(jobs.running("a"));
  EXPECT_EQ(jobs.label("a"), "first");
  // Two more requests while it runs: the second replaces the first (newest wins).
  jobs.submit("a", "second", produce(out, 2));
  jobs.submit("a", "third", produce(out, 3));
  for (int i = 0; i < 5; ++i) EXPECT_EQ(jobs.poll(), 0); // returns at once although the job cannot finish
  EXPECT_TRUE(out.empty());
  gate.release();
  drain(jobs);
  EXPECT_EQ(out, (std::vector<int>{1, 3}));
}

TEST(JobScheduler, CancelDropsTheResultAndTheTokenTellsTheWork) {
  JobScheduler jobs;
  std::vector<int> out;
  std::atomic<bool> sawCancel{false};
  Gate gate, started, recorded;
  jobs.submit("a", "slow", [&]() -> JobScheduler::Work {
    return [&](const CancelToken& token) -> JobScheduler::Apply {
      started.release();
      gate.wait();
      sawCancel = token.cancelled();
      recorded.release();
      return [&] { out.push_back(1); };
    };
  });
  jobs.poll();
  ASSERT_TRUE(jobs.running("a"));
  started.wait(); // the work runs on its worker (a cancel before that would drop it unrun)
  // A request that cancels the running job: its result is dropped, the new one runs.
  jobs.submit("a", "replacement", produce(out, 2), JobScheduler::Running::Cancel);
  EXPECT_FALSE(jobs.running("a"));
  gate.release();
  drain(jobs);
  // The cancelled job is no longer the lane's, so drain() does not wait for it: wait until it has looked at its
  // token (checked before it had, sawCancel was still false in about 1 run of 15 under load).
  recorded.wait();
  EXPECT_TRUE(sawCancel);
  EXPECT_EQ(out, std::vector<int>{2});

  // cancel(): nothing of the lane is applied.
  Gate gate2;
  jobs.submit("a", "again", produce(out, 3, &gate2));
  jobs.poll();
  jobs.submit("a", "pending", produce(out, 4));
  jobs.cancel("a");
  EXPECT_FALSE(jobs.busy("a"));
  gate2.release();
  drain(jobs);
  EXPECT_EQ(out, std::vector<int>{2});
}

TEST(JobScheduler, ALaneWaitsForItsPrerequisitesAndStartsWithTheirResults) {
  JobScheduler jobs;
  int body = 0;
  std::vector<int> seen;
  Gate gate;
  jobs.submit("body", "body", [&]() -> JobScheduler::Work {
    return [&](const CancelToken&) -> JobScheduler::Apply {
      gate.wait();
      return [&] { body = 42; };
    };
  });
  // The field request captures `body` when it starts, which must be after the body landed.
  jobs.submit("field", "field",
              [&]() -> JobScheduler::Work {
                const int b = body;
                return
                    [&seen, b](const CancelToken&) -> JobScheduler::Apply { return [&seen, b] { seen.push_back(b); }; };
              },
              JobScheduler::Running::Keep, {"body"});
  for (int i = 0; i < 5; ++i) jobs.poll();
  EXPECT_FALSE(jobs.running("field"));
  gate.release();
  drain(jobs);
  EXPECT_EQ(seen, std::vector<int>{42});
}

TEST(JobScheduler, ErrorsAreReportedAndTheLaneGoesOn) {
  std::vector<std::string> errors;
  JobScheduler jobs([&](const std::string& e) { errors.push_back(e); });
  std::vector<int> out;
  jobs.submit("a", "throws in work", []() -> JobScheduler::Work {
    return [](const CancelToken&) -> JobScheduler::Apply { throw std::runtime_error("bad input file x.obj"); };
  });
  drain(jobs);
  jobs.submit("a", "throws in start", []() -> JobScheduler::Work { throw std::runtime_error("no body"); });
  drain(jobs);
  jobs.submit("a", "nothing to do", []() -> JobScheduler::Work { return {}; });
  drain(jobs);
  jobs.submit("a", "fine", produce(out, 7));
  drain(jobs);
  EXPECT_EQ(errors, (std::vector<std::string>{"bad input file x.obj", "no body"}));
  EXPECT_EQ(out, std::vector<int>{7});
}

TEST(JobScheduler, DestructorJoinsRunningAndCancelledJobs) {
  std::atomic<int> finished{0};
  {
    JobScheduler jobs;
    for (const char* lane : {"a", "b"}) {
      jobs.submit(lane, lane, [&]() -> JobScheduler::Work {
        return [&](const CancelToken&) -> JobScheduler::Apply {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          ++finished;
          return {};
        };
      });
    }
    jobs.poll();
    jobs.cancel("b");
  }
  EXPECT_EQ(finished.load(), 2);
}

} // namespace
