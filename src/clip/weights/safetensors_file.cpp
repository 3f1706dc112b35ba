#include "clip/weights/safetensors_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/files/atomic_file.h"
#include "core/error.h"

namespace ig::clip {

namespace {

struct DtypeInfo {
  const char* name;
  torch::Dtype dtype;
  int64_t size;
};

const DtypeInfo kDtypes[] = {
    {"F32", torch::kFloat32, 4}, {"F16", torch::kFloat16, 2}, {"BF16", torch::kBFloat16, 2},
    {"F64", torch::kFloat64, 8}, {"I64", torch::kInt64, 8},   {"I32", torch::kInt32, 4},
    {"I16", torch::kInt16, 2},   {"I8", torch::kInt8, 1},     {"U8", torch::kUInt8, 1},
    {"BOOL", torch::kBool, 1},
};

const DtypeInfo* dtype_by_name(const std::string& s) {
  for (const auto& d : kDtypes)
    if (s == d.name) return &d;
  return nullptr;
}

const DtypeInfo* dtype_by_torch(torch::Dtype t) {
  for (const auto& d : kDtypes)
    if (t == d.dtype) return &d;
  return nullptr;
}

// A header number that must be an integer of int64_t's range. nlohmann's
// get<int64_t>() converts a float too, and one past that range (5.6e72 in
// "data_offsets", a fuzzer finding) is undefined behaviour, not an error.
int64_t header_int(const nlohmann::json& v, const std::string& path, const std::string& field) {
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)))
    fail(path, field, "expected an integer, got " + v.dump().substr(0, 40));
  return v.get<int64_t>();
}

std::vector<int64_t> header_ints(const nlohmann::json& v, const std::string& path, const std::string& field) {
  if (!v.is_array()) fail(path, field, "expected an array of integers");
  std::vector<int64_t> out;
  for (const auto& x : v) out.push_back(header_int(x, path, field));
  return out;
}

}  // namespace

SafetensorsFile read_safetensors(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, "", "cannot open safetensors file");
  const int64_t file_size = in.tellg();
  in.seekg(0);
  if (file_size < 8) fail(path, "header", "file too short for a safetensors header (" + std::to_string(file_size) + " bytes)");
  uint8_t len_bytes[8];
  in.read(reinterpret_cast<char*>(len_bytes), 8);
  uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | len_bytes[i];
  if (header_len > static_cast<uint64_t>(file_size - 8))
    fail(path, "header", "header length " + std::to_string(header_len) + " exceeds the file (truncated or not safetensors)");
  std::string header_text(header_len, '\0');
  in.read(header_text.data(), static_cast<std::streamsize>(header_len));
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(header_text);
  } catch (const std::exception& e) {
    fail(path, "header", std::string("invalid JSON: ") + e.what());
  }
  if (!header.is_object()) fail(path, "header", "expected a JSON object");

  const int64_t data_start = 8 + static_cast<int64_t>(header_len);
  const int64_t data_size = file_size - data_start;
  std::vector<char> data(static_cast<size_t>(data_size));
  in.read(data.data(), data_size);
  if (in.gcount() != data_size) fail(path, "data", "short read");

  SafetensorsFile out;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string& name = it.key();
    if (name == "__metadata__") {
      if (!it->is_object()) fail(path, "__metadata__", "expected an object of strings");
      for (auto m = it->begin(); m != it->end(); ++m)
        out.metadata[m.key()] = m->is_string() ? m->get<std::string>() : m->dump();
      continue;
    }
    const auto& e = *it;
    if (!e.is_object() || !e.contains("dtype") || !e.contains("shape") || !e.contains("data_offsets"))
      fail(path, name, "expected {dtype, shape, data_offsets}");
    if (!e["dtype"].is_string()) fail(path, name + ".dtype", "expected a string");
    const DtypeInfo* dt = dtype_by_name(e["dtype"].get<std::string>());
    if (!dt) fail(path, name, "unsupported dtype " + e["dtype"].get<std::string>());
    std::vector<int64_t> shape = header_ints(e["shape"], path, name + ".shape");
    int64_t numel = 1;
    for (int64_t s : shape) {
      if (s < 0) fail(path, name, "negative dimension");
      // The product and its bytes must stay in int64_t (signed overflow is undefined).
      if (s > 0 && numel > INT64_MAX / s / dt->size) fail(path, name + ".shape", "too many elements");
      numel *= s;
    }
    const auto offs = header_ints(e["data_offsets"], path, name + ".data_offsets");
    if (offs.size() != 2 || offs[0] < 0 || offs[1] < offs[0])
      fail(path, name, "bad data_offsets");
    if (offs[1] - offs[0] != numel * dt->size)
      fail(path, name, "data_offsets span " + std::to_string(offs[1] - offs[0]) + " bytes but the shape needs " +
                           std::to_string(numel * dt->size));
    if (offs[1] > data_size)
      fail(path, name, "data ends at byte " + std::to_string(data_start + offs[1]) + " but the file has " +
                           std::to_string(file_size) + " (truncated)");
    torch::Tensor t = torch::empty(shape, torch::TensorOptions().dtype(dt->dtype));
    if (numel > 0) std::memcpy(t.data_ptr(), data.data() + offs[0], static_cast<size_t>(numel * dt->size));
    out.names.push_back(name);
    out.tensors[name] = t;
  }
  return out;
}

void write_safetensors(const std::string& path, const std::vector<std::pair<std::string, torch::Tensor>>& tensors,
                       const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  std::vector<torch::Tensor> contiguous;
  int64_t offset = 0;
  for (const auto& [name, t0] : tensors) {
    torch::Tensor t = t0.to(torch::kCPU).contiguous();
    const DtypeInfo* dt = dtype_by_torch(t.scalar_type());
    if (!dt) fail(path, name, "cannot write this dtype to safetensors");
    const int64_t bytes = t.numel() * dt->size;
    header[name] = {{"dtype", dt->name}, {"shape", t.sizes().vec()}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
    contiguous.push_back(t);
  }
  std::string text = header.dump();
  while ((8 + text.size()) % 8 != 0) text.push_back(' ');
  AtomicFile af(path);
  {
    std::ofstream out(af.temp_path(), std::ios::binary);
    uint64_t n = text.size();
    char len_bytes[8];
    for (int i = 0; i < 8; ++i) len_bytes[i] = static_cast<char>((n >> (8 * i)) & 0xff);
    out.write(len_bytes, 8);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    for (const auto& t : contiguous)
      out.write(static_cast<const char*>(t.data_ptr()), static_cast<std::streamsize>(t.numel() * t.element_size()));
    if (!out) fail(path, "", "write failed");
  }
  af.commit();
}

}  // namespace ig::clip
