// Single-slot, race-free handoff of immutable values between threads: the producer publishes
// shared_ptr<const T>, each consumer takes the newest at its own rate (older ones are dropped;
// a value is freed when its last reader lets go). The lock only guards a pointer swap.
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

namespace bedlab::runner {

template <class T>
class LatestValue {
 public:
  // Returns the serial of the published value (1, 2, ...).
  std::uint64_t publish(std::shared_ptr<const T> v) {
    std::uint64_t s;
    {
      std::lock_guard<std::mutex> lock(mu_);
      value_ = std::move(v);
      s = ++serial_;
    }
    cv_.notify_all();
    return s;
  }
  // The newest value; `serial` (if given) receives its serial, read under the same lock.
  std::shared_ptr<const T> get(std::uint64_t* serial = nullptr) const {
    std::lock_guard<std::mutex> lock(mu_);
    if (serial) *serial = serial_;
    return value_;
  }
  std::uint64_t serial() const {
    std::lock_guard<std::mutex> lock(mu_);
    return serial_;
  }
  // Waits until a value newer than `seen` is published (or the timeout passes).
  std::shared_ptr<const T> wait_newer(std::uint64_t seen, std::chrono::milliseconds timeout) const {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return serial_ > seen; });
    return value_;
  }

 private:
  mutable std::mutex mu_;
  mutable std::condition_variable cv_;
  std::shared_ptr<const T> value_;
  std::uint64_t serial_ = 0;
};

}  // namespace bedlab::runner
