#pragma once
// Cooperative cancellation: the evolution engine's runner sets a flag, operators check it between stages
// (throwIfStopped) so a generation can be cancelled within a second even in the middle of an offspring.
#include "core/util/error.h"

#include <atomic>

namespace stylevo {

// Thrown by StopToken::throwIfStopped; the engine catches it and discards the offspring in flight.
class Cancelled : public Error {
public:
  Cancelled() : Error("cancelled") {}
};

class StopToken {
public:
  StopToken() = default; // never stops
  explicit StopToken(const std::atomic<bool>* flag) : flag_(flag) {}
  bool stopRequested() const { return flag_ && flag_->load(std::memory_order_relaxed); }
  void throwIfStopped() const {
    if (stopRequested()) throw Cancelled();
  }

private:
  const std::atomic<bool>* flag_ = nullptr;
};

} // namespace stylevo
