// Commands from the GUI (or a test) to the solver thread, applied at the next step boundary
// in the order they were posted. Each gets a sequence number; the runner reports the last
// one it applied, so a caller can wait for "my command has taken effect".
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace bedlab::runner {

struct Command {
  enum class Kind { Pause, Resume, Step, Reset, SetInletVelocity, ClearInletVelocity, SetParameter, Stop };
  Kind kind = Kind::Pause;
  double value = 0;        // SetInletVelocity: m/s
  int steps = 1;           // Step: how many
  std::string path, text;  // SetParameter: "a.b.c" and its JSON value
  std::uint64_t seq = 0;   // assigned by CommandQueue::push

  static Command of(Kind k) { Command c; c.kind = k; return c; }
  static Command pause() { return of(Kind::Pause); }
  static Command resume() { return of(Kind::Resume); }
  static Command step(int n = 1) { Command c = of(Kind::Step); c.steps = n; return c; }
  static Command reset() { return of(Kind::Reset); }
  static Command set_inlet_velocity(double u) { Command c = of(Kind::SetInletVelocity); c.value = u; return c; }
  static Command clear_inlet_velocity() { return of(Kind::ClearInletVelocity); }
  static Command set_parameter(std::string p, std::string v) {
    Command c = of(Kind::SetParameter); c.path = std::move(p); c.text = std::move(v); return c;
  }
  static Command stop() { return of(Kind::Stop); }
};

class CommandQueue {
 public:
  std::uint64_t push(Command c);
  std::vector<Command> drain();  // everything queued, oldest first
  // Blocks until a command is queued or the timeout passes; true if one is waiting.
  bool wait(std::chrono::milliseconds timeout);

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Command> q_;
  std::uint64_t next_seq_ = 1;
};

}  // namespace bedlab::runner
