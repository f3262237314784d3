// A small command-line reader: positional arguments plus --flag VALUE / --flag=VALUE / --switch.
// Unknown flags and missing values are InputErrors naming the flag.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace bedlab::cli {

class Args {
 public:
  // `valued`: flags that take a value (may repeat, e.g. --set); `switches`: flags without one.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& switches);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::optional<std::string> value(const std::string& flag) const;
  std::vector<std::string> values(const std::string& flag) const;
  double number(const std::string& flag, double def, double lo, double hi) const;
  long long integer(const std::string& flag, long long def, long long lo, long long hi) const;

 private:
  std::vector<std::string> positional_;
  std::multimap<std::string, std::string> values_;
};

}  // namespace bedlab::cli
