#include "sim/world/mujoco_env.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/robot/pd_joint_delta_pos.h"
#include "sim/world/scene_mjcf.h"

namespace ig::sim {

MujocoEnv::MujocoEnv(const std::string& task_name, const std::string& task_bodies_xml)
    : model_(load_model_from_xml(scene_xml(task_name, task_bodies_xml), task_name)),
      data_(mj_makeData(model_.get())),
      robot_(std::make_unique<PandaRobot>(model_.get())) {}

int MujocoEnv::state_dim() const {
  const mjModel* m = model_.get();
  return m->nq + m->nv + m->nu + m->nv + task_state_dim();
}

void MujocoEnv::forward() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_fwdConstraint overwrites qacc_warmstart with its solution; keep the
  // stored one so forward() leaves the state (and hence replay) untouched.
  std::vector<mjtNum> warm(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
  robot_->compensate_gravity(m, d);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  std::copy(warm.begin(), warm.end(), d->qacc_warmstart);
}

std::vector<float> MujocoEnv::step(const float* action) {
  for (int i = 0; i < PdJointDeltaPos::kActionDim; ++i)
    if (!std::isfinite(action[i])) fail("action", std::to_string(i), "is not a finite number");
  mjModel* m = model_.get();
  mjData* d = data_.get();
  PdJointDeltaPos::set_targets(*robot_, d, action);
  for (int s = 0; s < PdJointDeltaPos::kSubsteps; ++s) {
    mj_step1(m, d);  // positions, velocities, qfrc_bias at the current state
    robot_->compensate_gravity(m, d);
    mj_step2(m, d);  // actuation, constraints, implicit integration
  }
  round_state_to_float();
  forward();
  ++elapsed_steps_;
  return observation();
}

void MujocoEnv::round_state_to_float() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  auto r = [](mjtNum* v, int n) {
    for (int i = 0; i < n; ++i) v[i] = static_cast<float>(v[i]);
  };
  r(d->qpos, m->nq);
  r(d->qvel, m->nv);
  r(d->ctrl, m->nu);
  r(d->qacc_warmstart, m->nv);
}

std::vector<float> MujocoEnv::get_state() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::vector<float> s;
  s.reserve(state_dim());
  for (int i = 0; i < m->nq; ++i) s.push_back(static_cast<float>(d->qpos[i]));
  for (int i = 0; i < m->nv; ++i) s.push_back(static_cast<float>(d->qvel[i]));
  for (int i = 0; i < m->nu; ++i) s.push_back(static_cast<float>(d->ctrl[i]));
  for (int i = 0; i < m->nv; ++i) s.push_back(static_cast<float>(d->qacc_warmstart[i]));
  s.resize(state_dim());
  write_task_state(s.data() + (state_dim() - task_state_dim()));
  return s;
}

void MujocoEnv::set_state(const std::vector<float>& s) {
  if (static_cast<int>(s.size()) != state_dim())
    fail("env_state", "size", "expected " + std::to_string(state_dim()) + " values for " + task() + ", got " +
                                  std::to_string(s.size()));
  for (float v : s)
    if (!std::isfinite(v)) fail("env_state", "values", "contains a non-finite number");
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const float* p = s.data();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = *p++;
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = *p++;
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = *p++;
  for (int i = 0; i < m->nv; ++i) d->qacc_warmstart[i] = *p++;
  read_task_state(p);
  forward();
}

void MujocoEnv::begin_reset(std::mt19937_64& rng) {
  mj_resetData(model_.get(), data_.get());
  elapsed_steps_ = 0;
  robot_->set_start_pose(model_.get(), data_.get(), rng);
}

void MujocoEnv::finish_reset() {
  round_state_to_float();
  forward();
}

void MujocoEnv::rebuild(const std::string& task_bodies_xml) {
  ModelPtr model = load_model_from_xml(scene_xml(task(), task_bodies_xml), task());
  if (renderer_) renderer_->forget_model();  // its render context was made for the old model
  data_.reset(mj_makeData(model.get()));
  model_ = std::move(model);
  robot_ = std::make_unique<PandaRobot>(model_.get());
}

void MujocoEnv::check_reset_kwargs(const nlohmann::json& kw, const std::vector<std::string>& allowed) const {
  if (!kw.is_object()) fail("reset_kwargs", "", "must be a JSON object");
  for (auto it = kw.begin(); it != kw.end(); ++it) {
    if (it.key() == "seed" || std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
    std::string known = "seed";
    for (const auto& a : allowed) known += ", " + a;
    fail("reset_kwargs", it.key(), "unknown option for " + task() + " (known: " + known + ")");
  }
}

void MujocoEnv::place_free_body(int body, const double pos[3], double yaw) {
  const mjModel* m = model_.get();
  int j = m->body_jntadr[body];
  mjtNum* q = data_->qpos + m->jnt_qposadr[j];
  q[0] = pos[0];
  q[1] = pos[1];
  q[2] = pos[2];
  q[3] = std::cos(yaw / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(yaw / 2);
  int dof = m->jnt_dofadr[j];
  for (int k = 0; k < 6; ++k) data_->qvel[dof + k] = 0;
}

std::array<double, 7> MujocoEnv::body_pose(int body) const {
  std::array<double, 7> p{};
  for (int k = 0; k < 3; ++k) p[k] = data_->xpos[3 * body + k];
  for (int k = 0; k < 4; ++k) p[3 + k] = data_->xquat[4 * body + k];
  return p;
}

Array<uint8_t> MujocoEnv::render(const RenderOptions& opt) {
  if (!renderer_) renderer_ = std::make_unique<OffscreenRenderer>();
  return renderer_->render(model_.get(), data_.get(), opt.camera, opt.width, opt.height);
}

}  // namespace ig::sim
