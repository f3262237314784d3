// Time series of the scalar diagnostics (pressure drop, bed height, U) recorded by the
// solver thread at every publish, read incrementally by the GUI's chart. Bounded: when full
// the oldest half is dropped. Thread-safe.
#pragma once
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace bedlab::runner {

struct DiagnosticsSample {
  std::uint64_t generation = 0;  // incremented by every Reset
  double time_s = 0;
  double inlet_velocity_m_per_s = 0;
  std::map<std::string, double> values;
};

class DiagnosticsLog {
 public:
  explicit DiagnosticsLog(std::size_t capacity = 20000) : capacity_(capacity < 2 ? 2 : capacity) {}
  void append(DiagnosticsSample s);
  // Samples with index >= *cursor (indices count every sample ever appended); advances *cursor.
  std::vector<DiagnosticsSample> read_since(std::uint64_t* cursor) const;
  std::uint64_t appended() const;

 private:
  mutable std::mutex mu_;
  std::vector<DiagnosticsSample> samples_;
  std::uint64_t base_ = 0;  // index of samples_[0]
  std::size_t capacity_;
};

}  // namespace bedlab::runner
