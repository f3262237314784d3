// A validating reader over one JSON object of a scene file.
//
// Every getter names the field by its dotted path and states the allowed range in the error,
// so each module (DEM, CFD, LBM, outputs...) parses and checks its own section the same way.
// Call finish() last: any key that was never read is reported as unknown.
//
// Each getter is the declaration of its field: preceded by doc("one line"), it also feeds the
// generated scene reference (docs/scene.md, `bedlab-cli scene doc`) through a FieldDocRecorder.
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

// One declared field, as the scene reference lists it.
struct FieldDoc {
  std::string path;           // dotted, e.g. "particles.material.kn_N_per_m"
  std::string type;           // "number", "integer", "boolean", "string", "[x, y, z]", "array of numbers", "object"
  std::string allowed;        // range or choices
  std::string default_value;  // "required" when the key must be given
  std::string doc;            // the one-line doc string ("" when the declaration has none)
};

// While one is alive, every Fields getter on this thread records its declaration (first
// declaration of a path wins). Not nestable.
class FieldDocRecorder {
 public:
  FieldDocRecorder();
  ~FieldDocRecorder();
  FieldDocRecorder(const FieldDocRecorder&) = delete;
  FieldDocRecorder& operator=(const FieldDocRecorder&) = delete;
  const std::vector<FieldDoc>& fields() const { return fields_; }
  void add(FieldDoc d);

 private:
  std::vector<FieldDoc> fields_;
};

class Fields {
 public:
  // `obj` must be a JSON object; `path` is its dotted path ("" for the root).
  Fields(const Json& obj, std::string path);

  // The doc string of the next getter's field; default_text / allowed_text replace the recorded
  // default / range where those depend on other fields. Returns *this: f.doc("...").number(...).
  Fields& doc(std::string text, std::string default_text = {}, std::string allowed_text = {});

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
  // An array of min_count..max_count non-empty strings; absent: empty.
  std::vector<std::string> strings(const std::string& key, std::size_t min_count, std::size_t max_count);
  // A nested object (returns an empty object if absent and optional).
  Fields object(const std::string& key, bool required = false);
  const Json* raw(const std::string& key);  // marks the key as read; null if absent

  // Throws InputError for the first key that no getter asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const Json* find(const std::string& key, bool required);
  void declare(const std::string& key, const char* type, std::string allowed, std::string default_value);
  Json obj_;
  std::string path_;
  std::set<std::string> read_;
  std::string doc_, doc_default_, doc_allowed_;  // for the next getter
};

std::string format_number(double v);

}  // namespace bedlab
