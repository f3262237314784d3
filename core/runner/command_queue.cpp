#include "runner/command_queue.h"

namespace bedlab::runner {

std::uint64_t CommandQueue::push(Command c) {
  std::uint64_t s;
  {
    std::lock_guard<std::mutex> lock(mu_);
    s = c.seq = next_seq_++;
    q_.push_back(std::move(c));
  }
  cv_.notify_one();
  return s;
}

std::vector<Command> CommandQueue::drain() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Command> out(std::make_move_iterator(q_.begin()), std::make_move_iterator(q_.end()));
  q_.clear();
  return out;
}

bool CommandQueue::wait(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  return cv_.wait_for(lock, timeout, [&] { return !q_.empty(); });
}

}  // namespace bedlab::runner
