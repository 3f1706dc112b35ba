#include "sim/recording/recorded_state_scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "data/obs_layout.h"
#include "sim/robot/grasp_check.h"
#include "sim/recording/maniskill3_peg_draw.h"
#include "sim/tasks/peg_insertion.h"
#include "sim/tasks/pick_cube.h"
#include "sim/tasks/stack_cube.h"

namespace ig::sim {

namespace {

// ManiSkill3's articulation state: root pose (7), root velocity (6), qpos, qvel.
constexpr int64_t kRootPose = 0, kQpos = 13, kQvel = 22, kPandaState = 31;
constexpr int64_t kActorState = 13;  // pose (7), linear + angular velocity (6)
// ManiSkill3's Panda gripper under pd_joint_pos: action -1..1 -> target -0.01..0.04 m.
constexpr double kGripLow = -0.01, kGripHigh = 0.04;
// ManiSkill3 Panda.is_grasping's default max_angle (PickCube-v1, StackCube-v1 use it).
constexpr double kMs3GraspMaxAngle = 85.0;

struct SceneSpec {
  std::string env_id, task;
  std::vector<std::string> actors;  // ManiSkill3 actor names we need
};

const std::vector<SceneSpec>& scenes() {
  static const std::vector<SceneSpec> s = {{"PickCube-v1", "PickCube", {"cube", "goal_site"}},
                                           {"StackCube-v1", "StackCube", {"cubeA", "cubeB"}},
                                           {"PegInsertionSide-v1", "PegInsertionSide", {"peg", "box_with_hole"}}};
  return s;
}

}  // namespace

std::vector<std::string> RecordedStateScene::known_env_ids() {
  std::vector<std::string> v;
  for (const auto& s : scenes()) v.push_back(s.env_id);
  return v;
}

RecordedStateScene::RecordedStateScene(const std::string& env_id, const TrajectoryLayout& L, const std::string& file)
    : env_id_(env_id), file_(file) {
  const SceneSpec* spec = nullptr;
  for (const auto& s : scenes())
    if (s.env_id == env_id) spec = &s;
  if (!spec) {
    std::string known;
    for (const auto& id : known_env_ids()) known += (known.empty() ? "" : ", ") + id;
    fail(file, "env_info.env_id", "no scene of ours for '" + env_id + "' (known: " + known + ")");
  }
  actors_ = spec->actors;
  use(L);
  std::unique_ptr<Env> e = make_env(spec->task);
  env_.reset(dynamic_cast<MujocoEnv*>(e.release()));
  env_->reset(0);  // a valid scene to overwrite; every placed quantity comes from the file
  if (spec->task == "PickCube") {
    actor_body_["cube"] = static_cast<PickCube&>(*env_).cube_body();
  } else if (spec->task == "PegInsertionSide") {
    actor_body_["peg"] = static_cast<PegInsertionSide&>(*env_).peg_body();  // the box is static in the model
  } else {
    actor_body_["cubeA"] = static_cast<StackCube&>(*env_).cube_a();
    actor_body_["cubeB"] = static_cast<StackCube&>(*env_).cube_b();
  }
}

void RecordedStateScene::use(const TrajectoryLayout& L) {
  if (L.articulations.empty())
    fail(file_, L.group + "/env_states",
         "flat env_states: recorded states are placed only from ManiSkill3's named env_states/actors and "
         "env_states/articulations");
  // Columns of each named part, in the reader's concatenation order.
  robot_col_ = -1;
  actor_col_.clear();
  built_episode_ = -1;
  int64_t col = 0;
  for (size_t i = 0; i < L.state_parts.size(); ++i) {
    const std::string& part = L.state_parts[i];
    const int64_t dim = L.state_part_dims[i];
    const std::string field = L.group + "/" + part;
    if (part.rfind("env_states/articulations/", 0) == 0) {
      const std::string name = part.substr(25);
      if (name != "panda" && name != "panda_wristcam")
        fail(file_, field, "robot '" + name + "' is not the Panda (our scenes have only the Panda)");
      if (dim != kPandaState)
        fail(file_, field, "expected the Panda's 31 state columns (root pose 7, root velocity 6, qpos 9, qvel 9), got " +
                               std::to_string(dim));
      robot_ = name;
      robot_col_ = col;
    } else if (part.rfind("env_states/actors/", 0) == 0) {
      if (dim != kActorState) fail(file_, field, "expected 13 columns (pose 7, velocity 6), got " + std::to_string(dim));
      actor_col_[part.substr(18)] = col;
    }
    col += dim;
  }
  if (L.articulations.size() != 1)
    fail(file_, L.group + "/env_states/articulations",
         "expected one robot, found " + std::to_string(L.articulations.size()));
  for (const auto& a : actors_)
    if (!actor_col_.count(a)) fail(file_, L.group + "/env_states/actors/" + a, "missing (" + env_id_ + " records it)");
}

const PegInsertionSide& RecordedStateScene::peg_env() const { return static_cast<const PegInsertionSide&>(*env_); }

std::string RecordedStateScene::object_actor() const {
  if (env_id_ == "PickCube-v1") return "cube";
  if (env_id_ == "StackCube-v1") return "cubeA";
  return "peg";
}

void RecordedStateScene::build_peg_scene(const Episode& ep) {
  // PegInsertionSide-v1 records the episode seed, not the sizes: redraw them
  // as ManiSkill3 did (sim/recording/maniskill3_peg_draw.h) and check the draw against
  // the recorded reset state before anything is measured on it.
  const std::string where = "traj_" + std::to_string(ep.episode_id);
  if (ep.episode_seed < 0 || ep.episode_seed > 0xffffffffLL)
    fail(file_, where + ": episode_seed",
         std::to_string(ep.episode_seed) + " is not a numpy RandomState seed (0 .. 2^32 - 1)");
  const ManiSkill3PegDraw d = maniskill3_peg_draw(static_cast<uint32_t>(ep.episode_seed));
  const float* row0 = ep.env_states.row(0);
  const double peg_z = row0[actor_col_.at("peg") + 2], box_z = row0[actor_col_.at("box_with_hole") + 2];
  // metres: the fixture's heights equal the draw to 3e-9 (float32 storage);
  // another seed's sizes differ by far more (seed 1 vs 0: 0.05 mm in r).
  constexpr double kTol = 1e-5;
  if (std::abs(peg_z - d.size.radius) > kTol || std::abs(box_z - d.size.half_length) > kTol)
    fail(file_, where + "/env_states/actors/peg",
         "the sizes ManiSkill3 draws from episode_seed " + std::to_string(ep.episode_seed) + " (peg radius " +
             std::to_string(d.size.radius) + ", half-length " + std::to_string(d.size.half_length) +
             ") do not fit the recorded reset state (peg at z " + std::to_string(peg_z) + ", box at z " +
             std::to_string(box_z) + "): not recorded by PegInsertionSide-v1's single-environment reset as of "
             "ManiSkill3 b67eba7, so the object sizes are unknown");
  std::array<double, 7> box{};
  for (int k = 0; k < 7; ++k) box[k] = row0[actor_col_.at("box_with_hole") + k];
  PegInsertionSide& peg = static_cast<PegInsertionSide&>(*env_);
  peg.build_recorded(d.size, d.center, box);
  actor_body_["peg"] = peg.peg_body();
  built_episode_ = ep.episode_id;
}

std::string RecordedStateScene::grasp_flag() const {
  return env_id_ == "StackCube-v1" ? "is_cubeA_grasped" : "is_grasped";  // ManiSkill3's evaluate() names
}

std::array<float, 2> RecordedStateScene::recorded_fingers(const Episode& ep, int64_t t) const {
  return {ep.env_states.at(t, robot_col_ + kQpos + 7), ep.env_states.at(t, robot_col_ + kQpos + 8)};
}

RecordedStateScene::~RecordedStateScene() = default;

std::array<double, 7> RecordedStateScene::actor_pose(const std::string& name) const {
  std::array<double, 7> p{};
  const int64_t c = actor_col_.at(name);
  for (int k = 0; k < 7; ++k) p[k] = row_[c + k];
  return p;
}

void RecordedStateScene::set(const Episode& ep, int64_t t) {
  const std::string where = "traj_" + std::to_string(ep.episode_id) + "/env_states";
  if (t < 0 || t > ep.length()) fail(file_, where, "row " + std::to_string(t) + " out of range");
  if (env_id_ == "PegInsertionSide-v1" && built_episode_ != ep.episode_id) build_peg_scene(ep);
  row_.assign(ep.env_states.row(t), ep.env_states.row(t) + ep.env_states.dim(1));
  for (float v : row_)
    if (!std::isfinite(v)) fail(file_, where, "row " + std::to_string(t) + " holds a non-finite number");
  const float* root = row_.data() + robot_col_ + kRootPose;
  double off = 0;
  for (int k = 0; k < 3; ++k) off = std::max(off, std::abs(root[k] - panda::kBasePos[k]));
  if (off > 1e-3 || std::abs(std::abs(root[3]) - 1.0) > 1e-4)
    fail(file_, where + "/articulations/" + robot_,
         "the robot's base is not where our Panda stands (" + std::to_string(root[0]) + ", " + std::to_string(root[1]) +
             ", " + std::to_string(root[2]) + " vs -0.615, 0, 0, unrotated)");

  const mjModel* m = env_->model();
  const int nq = m->nq, nv = m->nv, nu = m->nu;
  std::vector<float> s = env_->get_state();  // qpos, qvel, ctrl, warm start, task state
  const PandaRobot& r = env_->robot();
  for (int i = 0; i < panda::kDof; ++i) {
    s[r.qpos_adr[i]] = row_[robot_col_ + kQpos + i];
    s[nq + r.dof_adr[i]] = row_[robot_col_ + kQvel + i];
  }
  for (const auto& [name, body] : actor_body_) {
    const int j = m->body_jntadr[body];
    const auto p = actor_pose(name);
    for (int k = 0; k < 7; ++k) s[m->jnt_qposadr[j] + k] = static_cast<float>(p[k]);
    for (int k = 0; k < 6; ++k) s[nq + m->jnt_dofadr[j] + k] = 0.f;  // objects at rest: only poses matter here
  }
  const int64_t a = std::max<int64_t>(t - 1, 0);  // the action that led to row t (row 0: the first)
  const float grip = ep.actions.dim(1) > 0 ? ep.actions.at(a, ep.actions.dim(1) - 1) : 1.f;
  const double target = kGripLow + (std::clamp(static_cast<double>(grip), -1.0, 1.0) + 1) / 2 * (kGripHigh - kGripLow);
  for (int i = 0; i < panda::kDof; ++i) {
    const int u = r.actuator[i];
    s[nq + nv + u] = i < panda::kArmDof ? s[r.qpos_adr[i]] : static_cast<float>(target);
  }
  for (int i = 0; i < nv; ++i) s[nq + nv + nu + i] = 0.f;
  if (env_id_ == "PickCube-v1") {  // PickCube's task state (the last 3 values) is its goal
    const auto g = actor_pose("goal_site");
    for (int k = 0; k < 3; ++k) s[s.size() - 3 + k] = static_cast<float>(g[k]);
  }
  env_->set_state(s);
}

std::map<std::string, bool> RecordedStateScene::flags() const {
  const mjModel* m = env_->model();
  const mjData* d = env_->data();
  // The grasp with ManiSkill3's default 85 degree rule, the peg's too: the
  // 20 degree rule of v1's peg reward misses the thin peg of episode 2 of
  // the fixture for 93 rows, held by both fingers with 25 N each but at an
  // angle in our finger geometry (docs/outside-demos.md).
  std::map<std::string, bool> f = {
      {grasp_flag(), is_grasped(m, d, env_->robot(), actor_body_.at(object_actor()), kMs3GraspMaxAngle)}};
  // pre_inserted is ManiSkill2's rule (v1 does not evaluate it); success
  // stays the file's own.
  if (env_id_ == "PegInsertionSide-v1") f["pre_inserted"] = f.at("is_grasped") && peg_env().aligned_with_hole();
  if (env_id_ == "StackCube-v1") {
    const auto A = actor_pose("cubeA"), B = actor_pose("cubeB");
    const double xy = std::hypot(A[0] - B[0], A[1] - B[1]);
    f["is_cubeA_on_cubeB"] = xy <= StackCube::kXyThresh && std::abs(A[2] - B[2] - 2 * StackCube::kHalfSize) <= StackCube::kZThresh;
  }
  return f;
}

double RecordedStateScene::tcp_to_object() const {
  const auto tcp = env_->robot().tcp_pose(env_->data());
  if (env_id_ == "PegInsertionSide-v1") {  // to the nearest point of the peg's axis
    const auto p = actor_pose("peg");
    const double L = peg_env().size().half_length;
    const mjtNum q[4] = {p[3], p[4], p[5], p[6]}, x_axis[3] = {1, 0, 0};
    mjtNum ax[3];
    mju_rotVecQuat(ax, x_axis, q);  // the peg's x axis in world
    const double d[3] = {tcp[0] - p[0], tcp[1] - p[1], tcp[2] - p[2]};
    const double s = std::clamp(d[0] * ax[0] + d[1] * ax[1] + d[2] * ax[2], -L, L);
    double r2 = 0;
    for (int k = 0; k < 3; ++k) r2 += (d[k] - s * ax[k]) * (d[k] - s * ax[k]);
    return std::sqrt(r2);
  }
  const auto o = actor_pose(object_actor());
  return std::sqrt((o[0] - tcp[0]) * (o[0] - tcp[0]) + (o[1] - tcp[1]) * (o[1] - tcp[1]) + (o[2] - tcp[2]) * (o[2] - tcp[2]));
}

std::vector<float> RecordedStateScene::observation() const {
  const ObsLayout& L = obs_layout(env_id_, -1, file_);
  const auto tcp = env_->robot().tcp_pose(env_->data());
  std::vector<float> o;
  o.reserve(L.dim());
  auto put = [&](const double* v, int n) {
    for (int k = 0; k < n; ++k) o.push_back(static_cast<float>(v[k]));
  };
  auto put_diff = [&](const double* to, const double* from) {
    for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(to[k] - from[k]));
  };
  std::map<std::string, std::array<double, 7>> pose;  // recorded actor poses, by ManiSkill3 name
  for (const auto& [name, c] : actor_col_) pose[name] = actor_pose(name);
  for (const ObsField& f : L.fields) {
    const float* rob = row_.data() + robot_col_;
    if (f.name == "qpos") {
      for (int k = 0; k < 9; ++k) o.push_back(rob[kQpos + k]);
    } else if (f.name == "qvel") {
      for (int k = 0; k < 9; ++k) o.push_back(rob[kQvel + k]);
    } else if (f.name == "is_grasped") {
      o.push_back(flags().at(grasp_flag()) ? 1.f : 0.f);
    } else if (f.name == "tcp_pose") {
      put(tcp.data(), 7);
    } else if (f.name == "goal_pos") {
      put(pose["goal_site"].data(), 3);
    } else if (f.name == "obj_pose") {
      put(pose["cube"].data(), 7);
    } else if (f.name == "tcp_to_obj_pos") {  // ManiSkill3: obj - tcp
      put_diff(pose["cube"].data(), tcp.data());
    } else if (f.name == "obj_to_goal_pos") {
      put_diff(pose["goal_site"].data(), pose["cube"].data());
    } else if (f.name == "cubeA_pose" || f.name == "cubeB_pose") {
      put(pose[f.name.substr(0, 5)].data(), 7);
    } else if (f.name == "tcp_to_cubeA_pos" || f.name == "tcp_to_cubeB_pos") {
      put_diff(pose[f.name.substr(7, 5)].data(), tcp.data());
    } else if (f.name == "cubeA_to_cubeB_pos") {
      put_diff(pose["cubeB"].data(), pose["cubeA"].data());
    } else if (f.name == "peg_pose") {
      put(pose["peg"].data(), 7);
    } else if (f.name == "peg_half_size" || f.name == "box_hole_pose" || f.name == "box_hole_radius") {
      const PegInsertionSide& peg = peg_env();
      const PegSize& s = peg.size();
      if (f.name == "peg_half_size") {
        const double h[3] = {s.half_length, s.radius, s.radius};
        put(h, 3);
      } else if (f.name == "box_hole_pose") {
        put(peg.hole_pose().data(), 7);
      } else {
        o.push_back(static_cast<float>(s.hole_radius()));
      }
    } else {
      fail(file_, "obs", "cannot derive " + env_id_ + "'s '" + f.name + "' from recorded states");
    }
  }
  if (static_cast<int64_t>(o.size()) != L.dim()) fail(file_, "obs", "derived observation does not fill " + env_id_ + "'s layout");
  return o;
}

bool RecordedStateScene::success_in_scene() const { return env_->evaluate().at("success"); }

Array<uint8_t> RecordedStateScene::render(const RenderOptions& opt) { return env_->render(opt); }

int64_t recorded_grasp_row(const RecordedStateScene& sc, const Episode& ep) {
  const int64_t T = ep.length(), g = ep.actions.dim(1) - 1;
  for (int64_t t = 2; t <= T; ++t) {
    if (ep.actions.at(t - 1, g) >= 0 || ep.actions.at(t - 2, g) >= 0) continue;
    const auto q = sc.recorded_fingers(ep, t), p = sc.recorded_fingers(ep, t - 1);
    bool still = true, apart = true;
    for (int k = 0; k < 2; ++k) {
      still = still && std::abs(q[k] - p[k]) < 1e-4f;
      apart = apart && q[k] > 1e-3f;
    }
    if (still && apart) return t;
  }
  return -1;
}

DerivedEpisode derive_recorded_episode(RecordedStateScene& sc, const Episode& recorded, const RenderOptions* render) {
  DerivedEpisode out{recorded, {}};
  Episode& ep = out.episode;
  const int64_t T = ep.length();
  std::map<std::string, std::vector<uint8_t>> flags;
  out.tcp_to_object.resize(T + 1);
  for (int64_t t = 0; t <= T; ++t) {
    sc.set(recorded, t);
    const std::vector<float> o = sc.observation();
    if (t == 0) ep.obs = Array<float>({T + 1, static_cast<int64_t>(o.size())});
    std::copy(o.begin(), o.end(), ep.obs.row(t));
    if (render) {
      const Array<uint8_t> f = sc.render(*render);
      if (t == 0) ep.frames = Array<uint8_t>({T + 1, f.dim(0), f.dim(1), 3});
      std::copy(f.data.begin(), f.data.end(), ep.frames.data.begin() + t * f.size());
      ep.camera = render->camera;
    }
    out.tcp_to_object[t] = sc.tcp_to_object();
    if (t > 0)  // infos/<flag>[t-1] describes the state after action t-1: row t
      for (const auto& [name, v] : sc.flags()) {
        flags[name].resize(T);
        flags[name][t - 1] = v;
      }
  }
  if (!flags.count("success")) flags["success"] = ep.success;  // the file's own success, as a flag
  ep.flags = std::move(flags);
  if (ep.info.empty()) ep.info = {{"success", !ep.success.empty() && ep.success.back()}};
  return out;
}

}  // namespace ig::sim
