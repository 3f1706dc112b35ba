#pragma once
// JSON files: parse errors and missing fields are reported with the file name.
#include <nlohmann/json.hpp>
#include <string>

namespace ig {

using json = nlohmann::json;

json read_json(const std::string& path);                       // throws ig::Error
void write_json_atomic(const std::string& path, const json& j);  // pretty, 2-space indent

// Typed access with a clear error: "FILE: FIELD: expected TYPE".
const json& require(const json& obj, const std::string& key, const std::string& file);

[[noreturn]] void fail_missing(const std::string& file, const std::string& field);
[[noreturn]] void fail_wrong_type(const std::string& file, const std::string& field, const json::exception& e);

// obj[key] as T, `fallback` when absent (a required field: `require` first).
// A value of another type is "FILE: FIELD: has the wrong type (...)", FIELD
// being the value's path in the file (e.g. "episodes[3].seed").
template <class T>
T value_as(const json& obj, const std::string& key, const std::string& file, const std::string& field, T fallback) {
  const auto it = obj.find(key);  // end() for a non-object too
  if (it == obj.end()) return fallback;
  try {
    return it->template get<T>();
  } catch (const json::exception& e) {
    fail_wrong_type(file, field, e);
  }
}

// obj[key] as T, which must be present ("FILE: FIELD: missing field").
template <class T>
T require_as(const json& obj, const std::string& key, const std::string& file, const std::string& field) {
  if (!obj.is_object() || !obj.contains(key)) fail_missing(file, field);
  return value_as<T>(obj, key, file, field, T{});
}

}  // namespace ig
