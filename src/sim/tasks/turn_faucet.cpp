#include "sim/tasks/turn_faucet.h"

#include <cmath>

#include "core/error.h"
#include "sim/tasks/episode_faucet.h"
#include "sim/world/scene_mjcf.h"

namespace ig::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;

// "faucet_camera": a close view of the faucet from the side away from the
// robot (pictures of the models; RenderOptions::camera).
std::string close_camera_xml() {
  return camera_xml({"faucet_camera", {TurnFaucet::kCenterX + 0.4, -0.4, 0.42}, {TurnFaucet::kCenterX, 0, 0.12}, 50});
}
}  // namespace

TurnFaucet::TurnFaucet()
    : MujocoEnv("TurnFaucet", faucet_mjcf(faucet_model(faucet_model_for_seed(0)), {0, 0, 0}, 0) + close_camera_xml()) {
  faucet_ = &faucet_model(faucet_model_for_seed(0));
  find_ids();
}

void TurnFaucet::find_ids() {
  joint_ = require_id(model_.get(), mjOBJ_JOINT, "faucet_joint");
  qadr_ = model_->jnt_qposadr[joint_];
  handle_ = require_id(model_.get(), mjOBJ_BODY, "faucet_handle");
  grip_site_ = require_id(model_.get(), mjOBJ_SITE, "handle_grip");
}

void TurnFaucet::reset(uint64_t seed, const nlohmann::json& kw) {
  check_reset_kwargs(kw, {"model_id"});
  faucet_ = &faucet_model_of_reset(kw, seed, "reset_kwargs");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  // ManiSkill2: faucet xy ~ U(+-0.05), yaw ~ U(+-pi/12); the handle starts
  // at its lower limit.
  const double x = kCenterX - 0.05 + 0.1 * u(rng), y = -0.05 + 0.1 * u(rng);
  const double yaw = -kPi / 12 + kPi / 6 * u(rng);
  rebuild(faucet_mjcf(*faucet_, {x, y, 0}, yaw) + close_camera_xml());
  find_ids();
  begin_reset(rng);
  data_->qpos[qadr_] = faucet_->q_min;
  finish_reset();
  target_angle_ = faucet_->q_min + kTargetFraction * (faucet_->q_max - faucet_->q_min);
  target_angle_diff_ = target_angle_ - current_angle();
  target_joint_axis_ = joint_axis();
  target_link_pos_ = handle_com();
}

double TurnFaucet::current_angle() const { return data()->qpos[qadr_]; }

std::array<double, 3> TurnFaucet::joint_axis() const {
  const mjtNum* a = data()->xaxis + 3 * joint_;
  return {a[0], a[1], a[2]};
}
std::array<double, 3> TurnFaucet::joint_anchor() const {
  const mjtNum* a = data()->xanchor + 3 * joint_;
  return {a[0], a[1], a[2]};
}
std::array<double, 3> TurnFaucet::grip_pos() const {
  const mjtNum* p = data()->site_xpos + 3 * grip_site_;
  return {p[0], p[1], p[2]};
}
std::array<double, 3> TurnFaucet::handle_com() const {
  const mjtNum* p = data()->xipos + 3 * handle_;
  return {p[0], p[1], p[2]};
}

bool TurnFaucet::finger_touches_handle() const {
  const mjModel* m = model_.get();
  const mjData* d = data();
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    for (int k = 0; k < 2; ++k) {
      const int f = robot_->finger_body[k];
      if ((b1 == f && b2 == handle_) || (b2 == f && b1 == handle_)) return true;
    }
  }
  return false;
}

void TurnFaucet::write_task_state(float* out) const {
  out[0] = static_cast<float>(target_angle_diff_);
  for (int k = 0; k < 3; ++k) out[1 + k] = static_cast<float>(target_joint_axis_[k]);
  for (int k = 0; k < 3; ++k) out[4 + k] = static_cast<float>(target_link_pos_[k]);
}

void TurnFaucet::read_task_state(const float* in) {
  target_angle_diff_ = in[0];
  for (int k = 0; k < 3; ++k) target_joint_axis_[k] = in[1 + k];
  for (int k = 0; k < 3; ++k) target_link_pos_[k] = in[4 + k];
}

std::vector<float> TurnFaucet::observation() const {
  std::vector<float> o;
  o.reserve(obs_dim());
  robot_->append_agent_obs(model_.get(), data(), o);
  auto push = [&](const auto& v) {
    for (double x : v) o.push_back(static_cast<float>(x));
  };
  push(robot_->tcp_pose(data()));
  o.push_back(static_cast<float>(target_angle_diff_));
  push(target_joint_axis_);
  push(target_link_pos_);
  push(handle_com());
  o.push_back(static_cast<float>(target_angle_ - current_angle()));
  return o;
}

std::map<std::string, bool> TurnFaucet::evaluate() const {
  return {{"is_contacted", finger_touches_handle()}, {"success", target_angle_ - current_angle() < 0}};
}

}  // namespace ig::sim
