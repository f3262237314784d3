#include "runner/diagnostics_log.h"

#include <algorithm>

namespace bedlab::runner {

void DiagnosticsLog::append(DiagnosticsSample s) {
  std::lock_guard<std::mutex> lock(mu_);
  if (samples_.size() >= capacity_) {
    const std::size_t drop = samples_.size() / 2;
    samples_.erase(samples_.begin(), samples_.begin() + std::ptrdiff_t(drop));
    base_ += drop;
  }
  samples_.push_back(std::move(s));
}

std::vector<DiagnosticsSample> DiagnosticsLog::read_since(std::uint64_t* cursor) const {
  std::lock_guard<std::mutex> lock(mu_);
  const std::uint64_t from = std::max(*cursor, base_);
  std::vector<DiagnosticsSample> out;
  if (from < base_ + samples_.size())
    out.assign(samples_.begin() + std::ptrdiff_t(from - base_), samples_.end());
  *cursor = base_ + samples_.size();
  return out;
}

std::uint64_t DiagnosticsLog::appended() const {
  std::lock_guard<std::mutex> lock(mu_);
  return base_ + samples_.size();
}

}  // namespace bedlab::runner
