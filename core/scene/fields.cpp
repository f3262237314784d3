#include "scene/fields.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bedlab {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

namespace {
const char* type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string range_text(double lo, double hi, bool open_lo, bool open_hi) {
  std::string l = std::isinf(lo) ? "(-inf" : (open_lo ? "(" : "[") + format_number(lo);
  std::string h = std::isinf(hi) ? "inf)" : format_number(hi) + (open_hi ? ")" : "]");
  return l + ", " + h;
}
}  // namespace

namespace {
thread_local FieldDocRecorder* t_recorder = nullptr;

std::string quoted_list(const std::vector<std::string>& v) {
  std::string list;
  for (const auto& a : v) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  return list;
}
std::string vec_text(const Vec3& v) {
  return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}
}  // namespace

FieldDocRecorder::FieldDocRecorder() {
  if (t_recorder) throw std::logic_error("FieldDocRecorder: one is already recording on this thread");
  t_recorder = this;
}
FieldDocRecorder::~FieldDocRecorder() { t_recorder = nullptr; }

void FieldDocRecorder::add(FieldDoc d) {
  for (const FieldDoc& f : fields_)
    if (f.path == d.path) return;
  fields_.push_back(std::move(d));
}

Fields& Fields::doc(std::string text, std::string default_text, std::string allowed_text) {
  doc_ = std::move(text);
  doc_default_ = std::move(default_text);
  doc_allowed_ = std::move(allowed_text);
  return *this;
}

void Fields::declare(const std::string& key, const char* type, std::string allowed, std::string default_value) {
  if (t_recorder)
    t_recorder->add({path_of(key), type, doc_allowed_.empty() ? std::move(allowed) : doc_allowed_,
                     doc_default_.empty() ? std::move(default_value) : doc_default_, doc_});
  doc_.clear();
  doc_default_.clear();
  doc_allowed_.clear();
}

Fields::Fields(const Json& obj, std::string path) : obj_(obj), path_(std::move(path)) {
  if (!obj_.is_object())
    throw InputError(path_.empty() ? "(scene)" : path_,
                     std::string("must be a JSON object, got ") + type_name(obj_));
}

bool Fields::has(const std::string& key) const { return obj_.contains(key); }

std::string Fields::path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void Fields::fail(const std::string& key, const std::string& message) const {
  throw InputError(key.empty() ? path_ : path_of(key), message);
}

const Json* Fields::find(const std::string& key, bool required) {
  read_.insert(key);
  auto it = obj_.find(key);
  if (it == obj_.end()) {
    if (required) fail(key, "is required but missing");
    return nullptr;
  }
  return &*it;
}

const Json* Fields::raw(const std::string& key) {
  declare(key, "object", "a JSON object", "{}");
  return find(key, false);
}

double Fields::number(const std::string& key, double lo, double hi, std::optional<double> def, bool open_lo,
                      bool open_hi) {
  declare(key, "number", range_text(lo, hi, open_lo, open_hi), def ? format_number(*def) : "required");
  const Json* j = find(key, !def.has_value());
  double v;
  if (!j) {
    v = *def;
    return v;
  }
  if (!j->is_number()) fail(key, std::string("must be a number in ") + range_text(lo, hi, open_lo, open_hi) +
                                     ", got " + type_name(*j));
  v = j->get<double>();
  bool bad = !std::isfinite(v) || (open_lo ? v <= lo : v < lo) || (open_hi ? v >= hi : v > hi);
  if (bad) fail(key, "= " + format_number(v) + " is outside the allowed range " + range_text(lo, hi, open_lo, open_hi));
  return v;
}

long long Fields::integer(const std::string& key, long long lo, long long hi, std::optional<long long> def) {
  declare(key, "integer", "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
          def ? std::to_string(*def) : "required");
  const Json* j = find(key, !def.has_value());
  if (!j) return *def;
  if (!j->is_number_integer() && !(j->is_number_float() && std::floor(j->get<double>()) == j->get<double>()))
    fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + type_name(*j));
  // Range check in double first: a huge float (1e300) must not be converted to long long.
  double dv = j->get<double>();
  if (!std::isfinite(dv) || dv < static_cast<double>(lo) || dv > static_cast<double>(hi))
    fail(key, "= " + format_number(dv) + " is outside the allowed range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  long long v = j->is_number_integer() ? j->get<long long>() : static_cast<long long>(dv);
  if (v < lo || v > hi)
    fail(key, "= " + std::to_string(v) + " is outside the allowed range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  return v;
}

bool Fields::boolean(const std::string& key, std::optional<bool> def) {
  declare(key, "boolean", "true, false", def ? (*def ? "true" : "false") : "required");
  const Json* j = find(key, !def.has_value());
  if (!j) return *def;
  if (!j->is_boolean()) fail(key, std::string("must be true or false, got ") + type_name(*j));
  return j->get<bool>();
}

std::string Fields::text(const std::string& key, std::optional<std::string> def) {
  declare(key, "string", "any", def ? "\"" + *def + "\"" : "required");
  const Json* j = find(key, !def.has_value());
  if (!j) return *def;
  if (!j->is_string()) fail(key, std::string("must be a string, got ") + type_name(*j));
  return j->get<std::string>();
}

std::string Fields::choice(const std::string& key, const std::vector<std::string>& allowed,
                           std::optional<std::string> def) {
  const std::string list = quoted_list(allowed);
  declare(key, "string", list, def ? "\"" + *def + "\"" : "required");
  const Json* j = find(key, !def.has_value());
  if (!j) return *def;
  if (!j->is_string()) fail(key, std::string("must be one of ") + list + ", got " + type_name(*j));
  std::string v = j->get<std::string>();
  for (const auto& a : allowed)
    if (a == v) return v;
  fail(key, "= \"" + v + "\" is not allowed; use one of " + list);
}

Vec3 Fields::vec3(const std::string& key, double lo, double hi, std::optional<Vec3> def) {
  declare(key, "[x, y, z]", "each in " + range_text(lo, hi, false, false), def ? vec_text(*def) : "required");
  const Json* j = find(key, !def.has_value());
  if (!j) return *def;
  if (!j->is_array() || j->size() != 3)
    fail(key, std::string("must be an array of 3 numbers [x, y, z], got ") + type_name(*j) +
                  (j->is_array() ? " of " + std::to_string(j->size()) : std::string()));
  Vec3 v;
  for (int c = 0; c < 3; ++c) {
    const Json& e = (*j)[c];
    if (!e.is_number()) fail(key, "component " + std::to_string(c) + " must be a number, got " + type_name(e));
    v[c] = e.get<double>();
    if (!std::isfinite(v[c]) || v[c] < lo || v[c] > hi)
      fail(key, "component " + std::to_string(c) + " = " + format_number(v[c]) + " is outside the allowed range " +
                    range_text(lo, hi, false, false));
  }
  return v;
}

std::vector<double> Fields::numbers(const std::string& key, double lo, double hi, std::size_t min_count) {
  declare(key, "array of numbers", "at least " + std::to_string(min_count) + ", each in " + range_text(lo, hi, false, false),
          "required");
  const Json* j = find(key, true);
  if (!j->is_array()) fail(key, std::string("must be an array of numbers, got ") + type_name(*j));
  if (j->size() < min_count) fail(key, "must hold at least " + std::to_string(min_count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const Json& e = (*j)[i];
    if (!e.is_number()) fail(key, "entry " + std::to_string(i) + " must be a number, got " + type_name(e));
    double v = e.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(key, "entry " + std::to_string(i) + " = " + format_number(v) + " is outside the allowed range " +
                    range_text(lo, hi, false, false));
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Fields::strings(const std::string& key, std::size_t min_count, std::size_t max_count) {
  const std::string count = std::to_string(min_count) + (max_count > min_count ? "-" + std::to_string(max_count) : "");
  declare(key, "array of strings", count + " non-empty strings", "[]");
  const Json* j = find(key, false);
  if (!j) return {};
  if (!j->is_array()) fail(key, std::string("must be an array of strings, got ") + type_name(*j));
  if (j->size() < min_count || j->size() > max_count)
    fail(key, "must hold " + count + " strings, got " + std::to_string(j->size()));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const Json& e = (*j)[i];
    if (!e.is_string() || e.get<std::string>().empty())
      fail(key, "entry " + std::to_string(i) + " must be a non-empty string, got " + type_name(e));
    out.push_back(e.get<std::string>());
  }
  return out;
}

Fields Fields::object(const std::string& key, bool required) {
  declare(key, "object", "", required ? "required" : "{}");
  const Json* j = find(key, required);
  if (!j) return Fields(Json::object(), path_of(key));
  return Fields(*j, path_of(key));
}

void Fields::finish() const {
  for (auto it = obj_.begin(); it != obj_.end(); ++it)
    if (!read_.count(it.key())) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(path_of(it.key()), "is not a known field here (known: " + known + ")");
    }
}

}  // namespace bedlab
