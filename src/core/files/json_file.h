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

}  // namespace ig
