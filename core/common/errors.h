// Error types that map onto the CLI exit codes (2 = bad input, 3 = numerical failure).
#pragma once
#include <stdexcept>
#include <string>

namespace bedlab {

// Bad input: a scene field, a CLI flag, a slider value or a file. `field` is the dotted
// path of the offending field (e.g. "particles.material.restitution").
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }
 private:
  std::string field_;
};

// A run stopped because the numbers went bad (NaN/Inf, blow-up). Names field, place and time.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNumerical = 3;

}  // namespace bedlab
