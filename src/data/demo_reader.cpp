// DemoReader (data/demo_file.h): opens, validates and reads demo files.
#include <algorithm>
#include <filesystem>
#include <regex>

#include "core/error.h"
#include "core/files/json_file.h"
#include "data/demo_file.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"
#include "data/hdf5/object_header_check.h"
#include "data/hdf5/symbol_table_check.h"

namespace fs = std::filesystem;

namespace ig {

std::string demo_json_path(const std::string& h5_path) { return fs::path(h5_path).replace_extension(".json").string(); }

namespace {

std::string shape_str(const std::vector<int64_t>& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

// ManiSkill3 nests env_states as groups (actors/<name>, articulations/<name>).
// Concatenation order: "actors" first, then "articulations", then any other
// member, each level in name order (HDF5's default link order, which is also
// what h5py lists). Leaves must be [T+1, k].
void collect_state_parts(hid_t group, const std::string& prefix, std::vector<std::string>& out) {
  std::vector<std::string> names = h5::child_names(group);
  auto rank = [](const std::string& n) { return n == "actors" ? 0 : n == "articulations" ? 1 : 2; };
  std::stable_sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  for (const auto& n : names) {
    if (h5::is_group(group, n)) {
      h5::Handle g(H5Gopen2(group, n.c_str(), H5P_DEFAULT));
      collect_state_parts(g.get(), prefix + "/" + n, out);
    } else if (h5::is_dataset(group, n)) {
      out.push_back(prefix + "/" + n);
    }
  }
}

}  // namespace

struct DemoReader::Impl {
  std::string path, json_path;
  nlohmann::json meta;
  h5::Handle file;
  std::vector<TrajectoryLayout> trajs;  // JSON episode order

  void open_hdf5();
  std::vector<std::string> trajectory_groups() const;
  void load_json(const std::vector<std::string>& groups);
  TrajectoryLayout validate(const std::string& group) const;
  void check_pair() const;
  void check_episode_length(size_t i) const;
  Array<float> read_env_states(hid_t g, const TrajectoryLayout& L) const;
};

void DemoReader::Impl::open_hdf5() {
  if (!fs::exists(path)) fail(path, "", "file not found");
  if (fs::is_directory(path)) fail(path, "", "is a directory, expected a .h5 demo file");
  const htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 <= 0) {
    const std::string detail = h5::last_error_detail();
    fail(path, "", "not a readable HDF5 file (truncated or never closed?)" + (detail.empty() ? "" : " [" + detail + "]"));
  }
  h5::check_root_object_header(path);  // libhdf5 reads it while opening (data/hdf5/object_header_check.h)
  file = h5::Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) {
    const std::string detail = h5::last_error_detail();
    fail(path, "", "not a readable HDF5 file (truncated or never closed?)" + (detail.empty() ? "" : " [" + detail + "]"));
  }
  // The root group's links are listed next (data/hdf5/symbol_table_check.h).
  h5::check_symbol_table(file.get(), path, "/");
}

std::vector<std::string> DemoReader::Impl::trajectory_groups() const {
  static const std::regex traj_re("traj_[0-9]+");
  std::vector<std::string> groups;
  for (const auto& n : h5::child_names(file.get()))
    if (std::regex_match(n, traj_re) && h5::is_group(file.get(), n)) groups.push_back(n);
  return groups;
}

void DemoReader::Impl::load_json(const std::vector<std::string>& groups) {
  if (!fs::exists(json_path)) fail(json_path, "", "missing (every demo .h5 needs the .json of the same name)");
  meta = read_json(json_path);
  if (!meta.is_object()) fail(json_path, "", "expected a JSON object");
  check_pair();  // first: a pair from two runs explains every later mismatch
  const auto& env_info = require(meta, "env_info", json_path);
  if (!env_info.is_object()) fail(json_path, "env_info", "expected an object");
  if (!require(env_info, "env_id", json_path).is_string()) fail(json_path, "env_info.env_id", "expected a string");
  const auto& eps = require(meta, "episodes", json_path);
  if (!eps.is_array()) fail(json_path, "episodes", "expected an array");
  if (eps.size() != groups.size())
    fail(json_path, "episodes", "lists " + std::to_string(eps.size()) + " episodes but " + path + " has " +
                                    std::to_string(groups.size()) + " traj_<id> groups");
  for (size_t i = 0; i < eps.size(); ++i) {
    const std::string field = "episodes[" + std::to_string(i) + "]";
    if (!eps[i].is_object()) fail(json_path, field, "expected an object");
    const auto& id = require(eps[i], "episode_id", json_path);
    if (!id.is_number_integer()) fail(json_path, field + ".episode_id", "expected an integer");
    const std::string g = "traj_" + std::to_string(id.get<int64_t>());
    if (std::find(groups.begin(), groups.end(), g) == groups.end())
      fail(json_path, field + ".episode_id", "no group " + g + " in " + path);
  }
}

// Files we wrote carry the same pair id in the .h5 (root attribute) and the
// .json (data/demo_writer.cpp); ManiSkill2's carry none. A difference means
// the two come from different runs (a kill between the two renames, or a
// file copied over one of them).
void DemoReader::Impl::check_pair() const {
  const std::string h5_id = h5::read_string_attribute(file.get(), "pair_id", path);
  std::string json_id;
  if (meta.contains("pair_id")) {
    if (!meta["pair_id"].is_string()) fail(json_path, "pair_id", "expected a string");
    json_id = meta["pair_id"].get<std::string>();
  }
  if (h5_id != json_id)
    fail(json_path, "pair_id",
         "is '" + json_id + "' but " + path + " has '" + h5_id +
             "': the .h5 and .json come from different runs (write them again together)");
}

// Each episode's JSON elapsed_steps (when given) is its number of actions.
void DemoReader::Impl::check_episode_length(size_t i) const {
  const auto& je = meta["episodes"][i];
  if (!je.contains("elapsed_steps")) return;
  const std::string field = "episodes[" + std::to_string(i) + "].elapsed_steps";
  if (!je["elapsed_steps"].is_number_integer()) fail(json_path, field, "expected an integer");
  const int64_t steps = je["elapsed_steps"].get<int64_t>();
  if (steps != trajs[i].length)
    fail(json_path, field,
         "is " + std::to_string(steps) + " but " + path + " " + trajs[i].group + " has " +
             std::to_string(trajs[i].length) + " actions (the .h5 and .json do not belong together)");
}

TrajectoryLayout DemoReader::Impl::validate(const std::string& group) const {
  TrajectoryLayout L;
  L.group = group;
  h5::Handle g = h5::open_group(file.get(), group, path);
  auto dataset_shape = [&](const std::string& name) {
    h5::Handle d = h5::open_dataset(g.get(), name, path, group);
    const h5::Kind k = h5::kind_of(d.get());
    if (k != h5::Kind::Float && k != h5::Kind::Integer && k != h5::Kind::Bool)
      fail(path, group + "/" + name, "expected a numeric dataset");
    return h5::shape_of(d.get());
  };
  auto bad_shape = [&](const std::string& name, const std::string& expected, const std::vector<int64_t>& got) {
    fail(path, group + "/" + name, "expected shape " + expected + ", got " + shape_str(got));
  };

  const auto a = dataset_shape("actions");
  if (a.size() != 2 || a[1] < 1) bad_shape("actions", "[T, A] (2-D)", a);
  if (a[0] < 1) fail(path, group + "/actions", "empty trajectory (T = 0)");
  L.length = a[0];
  L.action_dim = a[1];
  const std::string rows = "[" + std::to_string(L.length + 1) + ", D] (T+1 rows)";

  // ManiSkill3 recorders with obs_mode "none" (the motion planners' default)
  // leave an empty `obs` group; others write no `obs` at all. Both mean "no
  // observation stored": the states are still there.
  if (!h5::link_exists(g.get(), "obs")) {
    L.obs_stored = "absent";
  } else if (h5::is_group(g.get(), "obs")) {
    h5::Handle og = h5::open_group(g.get(), "obs", path);
    if (!h5::child_names(og.get()).empty())
      fail(path, group + "/obs", "is a non-empty group (image/dict observation mode); only flat state obs [T+1, D] is supported");
    L.obs_stored = "empty group";
  } else {
    const auto o = dataset_shape("obs");
    if (o.size() != 2 || o[0] != L.length + 1 || o[1] < 1) bad_shape("obs", rows, o);
    L.obs_dim = o[1];
  }

  if (h5::is_group(g.get(), "env_states")) {
    h5::Handle sg = h5::open_group(g.get(), "env_states", path);
    collect_state_parts(sg.get(), "env_states", L.state_parts);
    if (L.state_parts.empty()) fail(path, group + "/env_states", "group holds no datasets");
    for (const auto& part : L.state_parts) {
      if (part.rfind("env_states/actors/", 0) == 0) L.actors.push_back(part.substr(18));
      if (part.rfind("env_states/articulations/", 0) == 0) L.articulations.push_back(part.substr(25));
    }
  } else {
    L.state_parts = {"env_states"};
  }
  for (const auto& part : L.state_parts) {
    const auto s = dataset_shape(part);
    if (s.size() != 2 || s[0] != L.length + 1) bad_shape(part, "[" + std::to_string(L.length + 1) + ", k]", s);
    L.state_dim += s[1];
    L.state_part_dims.push_back(s[1]);
  }

  const auto su = dataset_shape("success");
  if (su.size() != 1 || su[0] != L.length) bad_shape("success", "[" + std::to_string(L.length) + "] (T)", su);

  if (h5::link_exists(g.get(), "rewards")) {
    const auto r = dataset_shape("rewards");
    if (r.size() != 1 || r[0] != L.length) bad_shape("rewards", "[" + std::to_string(L.length) + "] (T)", r);
    L.has_rewards = true;
  }

  if (h5::is_group(g.get(), "infos")) {
    h5::Handle ig_ = h5::open_group(g.get(), "infos", path);
    for (const auto& n : h5::child_names(ig_.get())) {
      if (!h5::is_dataset(ig_.get(), n)) continue;  // nested info groups carry no flags
      h5::Handle d(H5Dopen2(ig_.get(), n.c_str(), H5P_DEFAULT));
      const auto s = h5::shape_of(d.get());
      const h5::Kind k = h5::kind_of(d.get());
      const std::string field = "infos/" + n;
      if (n == "phase") {
        if (k != h5::Kind::Integer) fail(path, group + "/" + field, "expected an integer dataset");
        if (s.size() != 1 || s[0] != L.length) bad_shape(field, "[" + std::to_string(L.length) + "] (T)", s);
        L.has_phase = true;
        continue;
      }
      // Flags are bools (or 1-byte integers); other infos (ManiSkill3 keeps
      // e.g. elapsed_steps or distances there) are not flags and are skipped.
      h5::Handle t(H5Dget_type(d.get()));
      const bool flag_like = k == h5::Kind::Bool || (k == h5::Kind::Integer && H5Tget_size(t.get()) == 1);
      if (!flag_like) continue;
      if (s.size() != 1 || s[0] != L.length) bad_shape(field, "[" + std::to_string(L.length) + "] (T)", s);
      L.flags.push_back(n);
    }
  }

  if (h5::is_group(g.get(), "frames")) {
    h5::Handle fg = h5::open_group(g.get(), "frames", path);
    for (const auto& cam : h5::child_names(fg.get())) {
      const std::string field = "frames/" + cam;
      h5::Handle d = h5::open_dataset(fg.get(), cam, path, group + "/frames");
      const auto s = h5::shape_of(d.get());
      if (s.size() != 4 || s[0] != L.length + 1 || s[3] != 3)
        bad_shape(field, "[" + std::to_string(L.length + 1) + ", H, W, 3] (T+1 RGB frames)", s);
      h5::Handle t(H5Dget_type(d.get()));
      if (H5Tget_class(t.get()) != H5T_INTEGER || H5Tget_size(t.get()) != 1)
        fail(path, group + "/" + field, "expected uint8 pixels");
      L.cameras.push_back({cam, s[1], s[2], h5::storage_bytes(d.get())});
    }
  }
  return L;
}

DemoReader::DemoReader(const std::string& h5_path) {
  auto lock = h5_lock();
  // Built in a local so that, if validation throws, its HDF5 handles close
  // while the lock is still held (locals unwind before `lock`).
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.path = h5_path;
  m.json_path = demo_json_path(h5_path);
  // Order of checks: the HDF5 file itself, then its contents, then the JSON
  // against it, so each broken file gets the error that explains it.
  m.open_hdf5();
  const std::vector<std::string> groups = m.trajectory_groups();
  if (groups.empty()) fail(m.path, "", "contains no trajectories (no traj_<id> groups)");
  m.load_json(groups);
  for (const auto& ep : m.meta["episodes"]) {
    m.trajs.push_back(m.validate("traj_" + std::to_string(ep["episode_id"].get<int64_t>())));
    m.check_episode_length(m.trajs.size() - 1);
  }
  impl_ = std::move(impl);
}

DemoReader::~DemoReader() {
  if (!impl_) return;
  auto lock = h5_lock();
  impl_.reset();
}
DemoReader::DemoReader(DemoReader&&) noexcept = default;

const std::string& DemoReader::path() const { return impl_->path; }
const nlohmann::json& DemoReader::meta() const { return impl_->meta; }
const nlohmann::json& DemoReader::env_info() const { return impl_->meta.at("env_info"); }
std::string DemoReader::env_id() const { return env_info().at("env_id").get<std::string>(); }
std::string DemoReader::task() const { return std::regex_replace(env_id(), std::regex("-v[0-9]+$"), ""); }
int64_t DemoReader::size() const { return static_cast<int64_t>(impl_->trajs.size()); }

bool DemoReader::has_frames() const {
  return std::all_of(impl_->trajs.begin(), impl_->trajs.end(), [](const TrajectoryLayout& L) { return !L.cameras.empty(); });
}

const TrajectoryLayout& DemoReader::layout(int64_t i) const {
  if (i < 0 || i >= size())
    fail(impl_->path, "episode", std::to_string(i) + " out of range (file has " + std::to_string(size()) + ")");
  return impl_->trajs[i];
}

Array<float> DemoReader::Impl::read_env_states(hid_t g, const TrajectoryLayout& L) const {
  Array<float> out({L.length + 1, L.state_dim});
  int64_t col = 0;
  for (const auto& part : L.state_parts) {
    Array<float> p = h5::read_floats(g, part, path, L.group);
    const int64_t k = p.dim(1);
    for (int64_t r = 0; r <= L.length; ++r) std::copy(p.row(r), p.row(r) + k, out.row(r) + col);
    col += k;
  }
  return out;
}

Episode DemoReader::read(int64_t i, bool with_frames) const {
  const TrajectoryLayout& L = layout(i);
  const nlohmann::json& je = impl_->meta["episodes"][i];
  Episode ep;
  ep.episode_id = je["episode_id"].get<int64_t>();
  if (je.contains("episode_seed") && je["episode_seed"].is_number_integer()) ep.episode_seed = je["episode_seed"].get<int64_t>();
  if (je.contains("reset_kwargs") && je["reset_kwargs"].is_object()) ep.reset_kwargs = je["reset_kwargs"];
  if (je.contains("info") && je["info"].is_object()) ep.info = je["info"];
  if (je.contains("control_mode") && je["control_mode"].is_string()) ep.control_mode = je["control_mode"];
  if (je.contains("style") && je["style"].is_string()) ep.style = je["style"];

  auto lock = h5_lock();
  const std::string& file = impl_->path;
  h5::Handle g = h5::open_group(impl_->file.get(), L.group, file);
  ep.actions = h5::read_floats(g.get(), "actions", file, L.group);
  ep.obs = L.obs_stored == "flat" ? h5::read_floats(g.get(), "obs", file, L.group) : Array<float>({L.length + 1, 0});
  ep.env_states = impl_->read_env_states(g.get(), L);
  ep.success = h5::read_bools(g.get(), "success", file, L.group);
  if (L.has_rewards) ep.rewards = h5::read_floats(g.get(), "rewards", file, L.group).data;
  for (const auto& f : L.flags) ep.flags[f] = h5::read_bools(g.get(), "infos/" + f, file, L.group);
  if (L.has_phase) ep.phase = h5::read_int32(g.get(), "infos/phase", file, L.group);
  if (with_frames && !L.cameras.empty()) {
    ep.camera = L.cameras.front().camera;
    ep.frames = read_frames(i, ep.camera);
  }
  return ep;
}

Array<uint8_t> DemoReader::read_frames(int64_t i, const std::string& camera) const {
  const TrajectoryLayout& L = layout(i);
  if (L.cameras.empty()) fail(impl_->path, L.group + "/frames", "no frames stored (replay can re-render them)");
  std::string cam = camera.empty() ? L.cameras.front().camera : camera;
  if (std::none_of(L.cameras.begin(), L.cameras.end(), [&](const auto& c) { return c.camera == cam; }))
    fail(impl_->path, L.group + "/frames/" + cam, "no such camera");
  auto lock = h5_lock();
  h5::Handle g = h5::open_group(impl_->file.get(), L.group, impl_->path);
  return h5::read_uint8(g.get(), "frames/" + cam, impl_->path, L.group);
}

}  // namespace ig
