// A validating reader over one JSON object of a scene file.
//
// Every getter names the field by its dotted path and states the allowed range in the error,
// so each module (DEM, CFD, LBM, outputs...) parses and checks its own section the same way.
// Call finish() last: any key that was never read is reported as unknown.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/vec3.h"

namespace bedlab {

using Json = nlohmann::json;

class Fields {
 public:
  // `obj` must be a JSON object; `path` is its dotted path ("" for the root).
  Fields(const Json& obj, std::string path);

  bool has(const std::string& key) const;
  std::string path_of(const std::string& key) const;

  // Numbers in [lo, hi] (inclusive unless the open_* flags are set). Without a default the key is required.
  double number(const std::string& key, double lo, double hi, std::optional<double> def = std::nullopt,
                bool open_lo = false, bool open_hi = false);
  long long integer(const std::string& key, long long lo, long long hi, std::optional<long long> def = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> def = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> def = std::nullopt);
  // A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> def = std::nullopt);
  // [x, y, z] with each component in [lo, hi].
  Vec3 vec3(const std::string& key, double lo, double hi, std::optional<Vec3> def = std::nullopt);
  std::vector<double> numbers(const std::string& key, double lo, double hi, std::size_t min_count = 1);
  // A nested object (returns an empty object if absent and optional).
  Fields object(const std::string& key, bool required = false);
  const Json* raw(const std::string& key);  // marks the key as read; null if absent

  // Throws InputError for the first key that no getter asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const Json* find(const std::string& key, bool required);
  Json obj_;
  std::string path_;
  std::set<std::string> read_;
};

std::string format_number(double v);

}  // namespace bedlab
