#include "sim/experts/expert_policy.h"

#include <algorithm>
#include <cmath>

#include "sim/robot/diff_ik.h"
#include "sim/robot/pd_joint_delta_pos.h"

namespace ig::sim {

ExpertPolicy::ExpertPolicy(MujocoEnv& env, const ExpertStyle& style, uint64_t seed)
    : env_(env), style_(style), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}

void ExpertPolicy::advance_phase() {
  if (advanced_) return;
  advanced_ = true;
  if (!in_last_phase() && phase_done(phase_)) {
    ++phase_;
    steps_in_phase_ = 0;
    stalled_steps_ = 0;
    last_remaining_ = 1e9;
    tilting_ = false;
  }
}

void ExpertPolicy::act(float action[8]) {
  advance_phase();
  phase_action(phase_, action);
  ++steps_in_phase_;
  advanced_ = false;
}

double ExpertPolicy::dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

std::array<double, 3> ExpertPolicy::tcp() const {
  auto p = env_.robot().tcp_pose(env_.data());
  return {p[0], p[1], p[2]};
}

std::array<double, 3> ExpertPolicy::body_pos(int body) const {
  const mjtNum* x = env_.data()->xpos + 3 * body;
  return {x[0], x[1], x[2]};
}

double ExpertPolicy::body_yaw(int body) const {
  const mjtNum* R = env_.data()->xmat + 9 * body;
  return std::atan2(R[3], R[0]);
}

double ExpertPolicy::yaw_error(double yaw) const { return wrap_angle(yaw - hand_yaw(env_.data(), env_.robot())); }

double ExpertPolicy::choose_grasp_yaw(double object_yaw) const {
  return choose_grasp_yaw(object_yaw, {0, 0, 0}, {1e9, 1e9, 0});
}

double ExpertPolicy::choose_grasp_yaw(double object_yaw, const std::array<double, 3>& object,
                                      const std::array<double, 3>& neighbour) const {
  const double now = hand_yaw(env_.data(), env_.robot());
  const double q7 = env_.data()->qpos[env_.robot().qpos_adr[6]];
  const double nx = neighbour[0] - object[0], ny = neighbour[1] - object[1];
  const bool crowded = std::hypot(nx, ny) < 0.1;
  std::vector<std::pair<double, double>> all, clear;  // |rotation|, yaw
  for (int k = 0; k < 4; ++k) {
    double yaw = wrap_angle(object_yaw + k * M_PI / 2);
    double d = wrap_angle(yaw - now);
    // Joint 7 turns the hand about the downward tool axis: yaw up, q7 down.
    if (std::fabs(q7 - d) > 2.6) continue;
    all.push_back({std::fabs(d), yaw});
    // The fingers open along the world direction yaw - pi/2 (and back).
    const double cx = std::cos(yaw - M_PI / 2), cy = std::sin(yaw - M_PI / 2);
    if (!crowded || std::fabs(cx * nx + cy * ny) / std::hypot(nx, ny) < std::cos(M_PI / 4))
      clear.push_back({std::fabs(d), yaw});
  }
  auto& cands = clear.empty() ? all : clear;
  std::sort(cands.begin(), cands.end());
  if (cands.empty()) return now;
  return cands[std::min<size_t>(style_.yaw_rank, cands.size() - 1)].second;
}

double ExpertPolicy::follow_grasp_yaw(double chosen, double object_yaw) {
  double best = chosen, best_d = 1e9;
  for (int k = 0; k < 4; ++k) {
    double yaw = wrap_angle(object_yaw + k * M_PI / 2);
    double d = std::fabs(wrap_angle(yaw - chosen));
    if (d < best_d) best_d = d, best = yaw;
  }
  return best;
}

void ExpertPolicy::move_tcp(const std::array<double, 3>& target, double yaw, double gripper, bool noisy,
                            float action[8], double speed_scale) {
  drive(target, yaw, gripper, noisy, false, action, speed_scale);
}

void ExpertPolicy::reach_tcp(const std::array<double, 3>& target, double yaw, double gripper, bool noisy,
                             float action[8], double speed_scale) {
  const double remaining = dist(target, tcp());
  if (remaining > 0.003 && last_remaining_ - remaining < 3e-4) ++stalled_steps_;
  else stalled_steps_ = 0;
  last_remaining_ = remaining;
  tilting_ = tilting_ || stalled_steps_ >= 5;  // once tilted, stay free for the rest of the phase
  drive(target, yaw, gripper, noisy && !tilting_, tilting_, action, speed_scale);
}

void ExpertPolicy::drive(const std::array<double, 3>& target, double yaw, double gripper, bool noisy, bool tilt,
                         float action[8], double speed_scale) {
  IkLimits lim;
  if (tilt) {
    const mjtNum* R = env_.data()->xmat + 9 * env_.robot().hand_body;
    lim.free_rot_axis = {R[1], R[4], R[7]};  // the hand's y axis: the fingers' closing axis
  }
  double remaining = dist(target, tcp());
  lim.max_lin = std::min(style_.speed * speed_scale, std::max(0.002, style_.gain * remaining));
  lim.max_ang = std::max(0.02, 5.0 * style_.speed);
  auto q = top_down_quat(yaw);
  auto dq = ik_step(env_.model(), env_.data(), env_.robot(), target.data(), q.data(), lim);
  double peak = 0;
  for (double v : dq) peak = std::max(peak, std::fabs(v) / PdJointDeltaPos::kArmDelta);
  const double scale = peak > 1.0 ? 1.0 / peak : 1.0;  // keep the direction when saturating
  std::normal_distribution<double> noise(0.0, style_.noise);
  for (int i = 0; i < 7; ++i) {
    double a = dq[i] / PdJointDeltaPos::kArmDelta * scale;
    if (noisy && style_.noise > 0) a += noise(rng_);
    action[i] = static_cast<float>(std::clamp(a, -1.0, 1.0));
  }
  action[7] = static_cast<float>(gripper);
}

}  // namespace ig::sim
