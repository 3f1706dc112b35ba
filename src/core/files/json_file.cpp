#include "core/files/json_file.h"

#include "core/files/atomic_file.h"
#include "core/error.h"

namespace ig {

json read_json(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers past double's range (out_of_range 406)
    fail(path, "", std::string("not valid JSON (") + e.what() + ")");
  }
}

void write_json_atomic(const std::string& path, const json& j) { write_text_atomic(path, j.dump(2) + "\n"); }

const json& require(const json& obj, const std::string& key, const std::string& file) {
  if (!obj.is_object() || !obj.contains(key)) fail_missing(file, key);
  return obj.at(key);
}

void fail_missing(const std::string& file, const std::string& field) { fail(file, field, "missing field"); }

void fail_wrong_type(const std::string& file, const std::string& field, const json::exception& e) {
  fail(file, field, std::string("has the wrong type (") + e.what() + ")");
}

}  // namespace ig
