#include "args.h"

#include <cmath>

#include "common/errors.h"
#include "scene/fields.h"

namespace bedlab::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
           const std::set<std::string>& switches) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string flag = a, val;
    bool inline_value = false;
    if (auto eq = a.find('='); eq != std::string::npos) {
      flag = a.substr(0, eq);
      val = a.substr(eq + 1);
      inline_value = true;
    }
    if (valued.count(flag)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw InputError(flag, "needs a value");
        val = argv[++i];
      }
      values_.emplace(flag, val);
    } else if (switches.count(flag)) {
      if (inline_value) throw InputError(flag, "takes no value");
      values_.emplace(flag, "");
    } else {
      std::string known;
      for (const auto& k : valued) known += " " + k;
      for (const auto& k : switches) known += " " + k;
      throw InputError(flag, "is not a flag of this command (known:" + known + ")");
    }
  }
}

std::optional<std::string> Args::value(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::values(const std::string& flag) const {
  std::vector<std::string> out;
  auto [a, b] = values_.equal_range(flag);
  for (auto it = a; it != b; ++it) out.push_back(it->second);
  return out;
}

double Args::number(const std::string& flag, double def, double lo, double hi) const {
  auto v = value(flag);
  if (!v) return def;
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string range = "[" + format_number(lo) + ", " + format_number(hi) + "]";
  if (used != v->size() || !std::isfinite(x)) throw InputError(flag, "\"" + *v + "\" is not a number in " + range);
  if (x < lo || x > hi) throw InputError(flag, "= " + *v + " is outside the allowed range " + range);
  return x;
}

long long Args::integer(const std::string& flag, long long def, long long lo, long long hi) const {
  auto v = value(flag);
  if (!v) return def;
  std::size_t used = 0;
  long long x = 0;
  try {
    x = std::stoll(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (used != v->size()) throw InputError(flag, "\"" + *v + "\" is not an integer in " + range);
  if (x < lo || x > hi) throw InputError(flag, "= " + *v + " is outside the allowed range " + range);
  return x;
}

}  // namespace bedlab::cli
