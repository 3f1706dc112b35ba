#include "clip/weights/torchscript_archive.h"

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/api/compilation_unit.h>
#include <torch/csrc/jit/serialization/import_read.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace ig::clip {

bool is_zip_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[4] = {0, 0, 0, 0};
  in.read(sig, 4);
  return in.gcount() == 4 && sig[0] == 'P' && sig[1] == 'K' && sig[2] == 3 && sig[3] == 4;
}

namespace {

// Each unpickled TorchScript object becomes an empty Object; its state
// (the attribute dict) is kept here, keyed by the object.
using StateTable = std::map<const c10::ivalue::Object*, c10::IValue>;

void collect(const c10::IValue& v, const std::string& prefix, const StateTable& states, StateDict& out) {
  if (v.isTensor()) {
    out[prefix] = v.toTensor();
    return;
  }
  if (!v.isObject()) return;  // bools (training), ints, strings: not weights
  auto it = states.find(v.toObject().get());
  if (it == states.end() || !it->second.isGenericDict()) return;
  for (const auto& kv : it->second.toGenericDict()) {
    if (!kv.key().isString()) continue;
    collect(kv.value(), prefix.empty() ? kv.key().toStringRef() : prefix + "." + kv.key().toStringRef(), states, out);
  }
}

}  // namespace

ArchiveWeights read_torchscript_archive(const std::string& path) {
  std::unique_ptr<caffe2::serialize::PyTorchStreamReader> reader;
  try {
    reader = std::make_unique<caffe2::serialize::PyTorchStreamReader>(path);
  } catch (const std::exception& e) {
    fail(path, "", std::string("not a readable TorchScript/PyTorch zip archive: ") + c10::str(e.what()).substr(0, 200));
  }
  if (!reader->hasRecord("data.pkl")) fail(path, "data.pkl", "missing record (not a TorchScript archive)");

  auto cu = std::make_shared<torch::jit::CompilationUnit>();
  StateTable states;
  std::vector<c10::intrusive_ptr<c10::ivalue::Object>> keep;  // owners of the table's keys
  torch::jit::TypeResolver resolve = [&](const c10::QualifiedName& qn) {
    return c10::StrongTypePtr(cu, c10::ClassType::create(qn, cu));
  };
  torch::jit::ObjLoader load = [&](const c10::StrongTypePtr& type, c10::IValue state) {
    auto obj = c10::ivalue::Object::create(type, 0);
    states[obj.get()] = std::move(state);
    keep.push_back(obj);
    return obj;
  };
  c10::IValue root;
  try {
    root = torch::jit::readArchiveAndTensors("data", "", "", resolve, load, c10::Device(c10::kCPU), *reader);
  } catch (const std::exception& e) {
    std::string what = e.what();
    fail(path, "data.pkl", "cannot unpickle the module tree (truncated or corrupt archive?): " +
                               what.substr(0, what.find('\n')));
  }

  ArchiveWeights out;
  collect(root, "", states, out.tensors);
  if (out.tensors.empty()) fail(path, "data.pkl", "no tensors found in the module tree");

  if (reader->hasRecord("extra/clip_config.json")) {
    auto [ptr, size] = reader->getRecord("extra/clip_config.json");
    const std::string text(static_cast<const char*>(ptr.get()), size);
    try {
      const auto j = nlohmann::json::parse(text);
      for (auto it = j.begin(); it != j.end(); ++it)
        out.config[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
    } catch (const std::exception& e) {
      fail(path, "extra/clip_config.json", std::string("invalid JSON: ") + e.what());
    }
  }
  return out;
}

}  // namespace ig::clip
