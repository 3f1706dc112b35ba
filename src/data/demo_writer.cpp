// DemoWriter (data/demo_file.h): writes demo files atomically.
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "core/files/sha256.h"
#include "core/version.h"
#include "data/demo_file.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"

namespace fs = std::filesystem;

namespace ig {

namespace {

// Frames compress well (flat table, plain background) and are read one
// trajectory at a time; one frame per chunk keeps random access cheap.
constexpr int kFrameDeflateLevel = 4;

void check_episode(const Episode& ep, const std::string& file) {
  const std::string where = "episode " + std::to_string(ep.episode_id);
  auto bad = [&](const std::string& field, const std::string& what) { fail(file, where + ": " + field, what); };
  if (ep.actions.ndim() != 2 || ep.actions.dim(0) < 1 || ep.actions.dim(1) < 1) bad("actions", "expected [T, A] with T, A >= 1");
  const int64_t T = ep.actions.dim(0);
  if (ep.actions.size() != T * ep.actions.dim(1)) bad("actions", "data size does not match shape");
  if (ep.obs.ndim() != 2 || ep.obs.dim(0) != T + 1 || ep.obs.size() != ep.obs.dim(0) * ep.obs.dim(1))
    bad("obs", "expected [T+1, D] = [" + std::to_string(T + 1) + ", D]");
  if (ep.env_states.ndim() != 2 || ep.env_states.dim(0) != T + 1 ||
      ep.env_states.size() != ep.env_states.dim(0) * ep.env_states.dim(1))
    bad("env_states", "expected [T+1, E] = [" + std::to_string(T + 1) + ", E]");
  if (static_cast<int64_t>(ep.success.size()) != T) bad("success", "expected T = " + std::to_string(T) + " values");
  if (!ep.rewards.empty() && static_cast<int64_t>(ep.rewards.size()) != T) bad("rewards", "expected T values or none");
  if (!ep.phase.empty() && static_cast<int64_t>(ep.phase.size()) != T) bad("infos/phase", "expected T values or none");
  for (const auto& [name, v] : ep.flags) {
    if (name.empty() || name == "phase" || name.find('/') != std::string::npos) bad("infos/" + name, "invalid flag name");
    if (static_cast<int64_t>(v.size()) != T) bad("infos/" + name, "expected T = " + std::to_string(T) + " values");
  }
  if (!ep.frames.empty()) {
    const auto& f = ep.frames;
    if (f.ndim() != 4 || f.dim(0) != T + 1 || f.dim(3) != 3 || f.size() != Array<uint8_t>::count(f.shape))
      bad("frames", "expected [T+1, H, W, 3] = [" + std::to_string(T + 1) + ", H, W, 3]");
    if (ep.camera.empty() || ep.camera.find('/') != std::string::npos) bad("camera", "invalid camera name");
  }
}

}  // namespace

struct DemoWriter::Impl {
  std::string h5_path, json_path;
  std::unique_ptr<AtomicFile> h5_tmp, json_tmp;
  h5::Handle file;
  nlohmann::json env_info, extra = nlohmann::json::object();
  nlohmann::json episodes = nlohmann::json::array();
  std::set<int64_t> ids;
  bool committed = false;

  void write_episode(const Episode& ep);
};

DemoWriter::DemoWriter(const std::string& h5_path, const nlohmann::json& env_info) {
  if (!env_info.is_object() || !env_info.contains("env_id") || !env_info["env_id"].is_string())
    fail(h5_path, "env_info.env_id", "writer needs an env_info object with a string env_id");
  auto lock = h5_lock();
  auto impl = std::make_unique<Impl>();
  impl->h5_path = h5_path;
  impl->json_path = demo_json_path(h5_path);
  impl->env_info = env_info;
  impl->h5_tmp = std::make_unique<AtomicFile>(h5_path);
  impl->json_tmp = std::make_unique<AtomicFile>(impl->json_path);
  // STRONG close (h5::create_file): commit() never renames a half-flushed file.
  impl->file = h5::create_file(impl->h5_tmp->temp_path(), h5_path);
  h5::write_int_attribute(impl->file.get(), "version", kDemoFormatVersion, h5_path);
  impl_ = std::move(impl);
}

DemoWriter::~DemoWriter() {
  if (!impl_) return;
  auto lock = h5_lock();
  impl_->file.reset();
  impl_.reset();  // AtomicFile destructors remove uncommitted temporaries
}

void DemoWriter::Impl::write_episode(const Episode& ep) {
  const std::string file_name = h5_path;
  const int64_t T = ep.length();
  h5::Handle g = h5::create_group(file.get(), "traj_" + std::to_string(ep.episode_id), file_name);
  h5::write_dataset(g.get(), "actions", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, ep.actions.shape, ep.actions.data.data(), file_name);
  // Bools are written as h5py's enum (FALSE=0, TRUE=1) from 0/1 bytes, the
  // enum's raw values, so memory and file type are the same enum.
  h5::Handle bool_t = h5::bool_type();
  auto as_01 = [](const std::vector<uint8_t>& v) {
    std::vector<uint8_t> b(v.size());
    for (size_t i = 0; i < v.size(); ++i) b[i] = v[i] != 0;
    return b;
  };
  h5::write_dataset(g.get(), "success", bool_t.get(), bool_t.get(), {T}, as_01(ep.success).data(), file_name);
  h5::write_dataset(g.get(), "env_states", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, ep.env_states.shape, ep.env_states.data.data(), file_name);
  h5::write_dataset(g.get(), "obs", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, ep.obs.shape, ep.obs.data.data(), file_name);
  if (!ep.rewards.empty())
    h5::write_dataset(g.get(), "rewards", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, {T}, ep.rewards.data(), file_name);
  if (!ep.flags.empty() || !ep.phase.empty()) {
    h5::Handle infos = h5::create_group(g.get(), "infos", file_name);
    for (const auto& [name, v] : ep.flags)
      h5::write_dataset(infos.get(), name, bool_t.get(), bool_t.get(), {T}, as_01(v).data(), file_name);
    if (!ep.phase.empty())
      h5::write_dataset(infos.get(), "phase", H5T_NATIVE_INT32, H5T_STD_I32LE, {T}, ep.phase.data(), file_name);
  }
  if (!ep.frames.empty()) {
    h5::Handle fg = h5::create_group(g.get(), "frames", file_name);
    const auto& s = ep.frames.shape;
    h5::write_dataset(fg.get(), ep.camera, H5T_NATIVE_UINT8, H5T_STD_U8LE, s, ep.frames.data.data(), file_name,
                      {{1, s[1], s[2], s[3]}, kFrameDeflateLevel});
  }
}

void DemoWriter::append(const Episode& ep) {
  check_episode(ep, impl_->h5_path);
  auto lock = h5_lock();
  if (impl_->committed) fail(impl_->h5_path, "", "append after commit");
  if (!impl_->ids.insert(ep.episode_id).second)
    fail(impl_->h5_path, "episode " + std::to_string(ep.episode_id), "duplicate episode_id");
  impl_->write_episode(ep);
  nlohmann::json je = {{"episode_id", ep.episode_id},     {"episode_seed", ep.episode_seed},
                       {"reset_kwargs", ep.reset_kwargs}, {"control_mode", ep.control_mode},
                       {"elapsed_steps", ep.length()},    {"info", ep.info}};
  if (!ep.style.empty()) je["style"] = ep.style;
  impl_->episodes.push_back(std::move(je));
}

int64_t DemoWriter::size() const {
  auto lock = h5_lock();
  return static_cast<int64_t>(impl_->episodes.size());
}

void DemoWriter::set_meta(const std::string& key, const nlohmann::json& value) {
  if (key == "env_info" || key == "episodes" || key == "version" || key == "commit_info" || key == "dataset")
    fail(impl_->h5_path, key, "is written by the demo writer itself");
  auto lock = h5_lock();
  impl_->extra[key] = value;
}

void DemoWriter::commit() {
  auto lock = h5_lock();
  Impl& m = *impl_;
  if (m.committed) fail(m.h5_path, "", "commit called twice");
  if (m.episodes.empty()) fail(m.h5_path, "", "no episodes to write (a demo file needs at least one)");
  nlohmann::json j = {{"version", kDemoFormatVersion},
                      {"dataset", fs::path(m.h5_path).stem().string()},
                      {"env_info", m.env_info},
                      {"commit_info", {{"program", "infoground"}, {"version", INFOGROUND_VERSION}}}};
  for (const auto& [k, v] : m.extra.items()) j[k] = v;
  j["episodes"] = m.episodes;
  // The pair id ties the .h5 to this very .json (the readers compare them):
  // a hash of the JSON's content, so equal runs still give equal bytes --
  // also under another file name (the dataset name is left out).
  nlohmann::json content = j;
  content.erase("dataset");
  const std::string pair_id = sha256_hex(content.dump()).substr(0, 32);
  j["pair_id"] = pair_id;
  h5::write_string_attribute(m.file.get(), "pair_id", pair_id, m.h5_path);
  h5::close_file(m.file, m.h5_path);
  {
    std::ofstream out(m.json_tmp->temp_path(), std::ios::binary);
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) fail(m.json_path, "", "write failed");
  }
  // Two renames cannot be one atomic step; a reader that comes between them,
  // or after a kill there, finds pair ids that differ and says so.
  m.h5_tmp->commit();
  m.json_tmp->commit();
  m.committed = true;
}

}  // namespace ig
