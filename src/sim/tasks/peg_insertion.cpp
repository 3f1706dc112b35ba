#include "sim/tasks/peg_insertion.h"

#include <cmath>

#include "core/error.h"
#include "sim/robot/grasp_check.h"

namespace ig::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<double, 4> yaw_quat(double yaw) { return {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}; }

double kwarg(const nlohmann::json& kw, const char* key, double drawn) {
  if (!kw.contains(key)) return drawn;
  const auto& v = kw.at(key);
  if (!v.is_number()) fail("reset_kwargs", key, "must be a number (metres)");
  return v.get<double>();
}

std::string default_scene() {
  const PegSize s;
  return peg_body_mjcf(s, {0, -0.2, s.radius}, yaw_quat(kPi / 2)) +
         box_with_hole_mjcf(s, {0, 0}, {0, 0.3, s.half_length}, yaw_quat(kPi / 2));
}

}  // namespace

PegInsertionSide::PegInsertionSide() : MujocoEnv("PegInsertionSide", default_scene()) { find_ids(); }

void PegInsertionSide::find_ids() {
  peg_ = require_id(model_.get(), mjOBJ_BODY, "peg");
  peg_head_site_ = require_id(model_.get(), mjOBJ_SITE, "peg_head");
  hole_site_ = require_id(model_.get(), mjOBJ_SITE, "box_hole");
}

void PegInsertionSide::reset(uint64_t seed, const nlohmann::json& kw) {
  check_reset_kwargs(kw, {"peg_half_length", "peg_radius", "hole_clearance"});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  // ManiSkill2 order: sizes, hole offset, peg pose, box pose; then the robot.
  PegSize s;
  s.half_length = uniform(PegTrainingRange::half_length_lo, PegTrainingRange::half_length_hi);
  s.radius = uniform(PegTrainingRange::radius_lo, PegTrainingRange::radius_hi);
  const double cu = uniform(-1, 1), cv = uniform(-1, 1);
  const double peg_x = uniform(-0.1, 0.1), peg_y = uniform(-0.3, 0.0);
  const double peg_yaw = kPi / 2 + uniform(-kPi / 3, kPi / 3);
  const double box_x = uniform(-0.05, 0.05), box_y = uniform(0.2, 0.4);
  const double box_yaw = kPi / 2 + uniform(-kPi / 8, kPi / 8);
  s.half_length = kwarg(kw, "peg_half_length", s.half_length);
  s.radius = kwarg(kw, "peg_radius", s.radius);
  s.clearance = kwarg(kw, "hole_clearance", s.clearance);
  validate_peg_size(s, "reset_kwargs");
  size_ = s;
  // The hole axis sits up to 0.5 (L - r) off the box centre in y and z.
  const std::array<double, 2> center{max_hole_offset(s) * cu, max_hole_offset(s) * cv};
  rebuild(peg_body_mjcf(s, {peg_x, peg_y, s.radius}, yaw_quat(peg_yaw)) +
          box_with_hole_mjcf(s, center, {box_x, box_y, s.half_length}, yaw_quat(box_yaw)));
  find_ids();
  begin_reset(rng);
  const double p[3] = {peg_x, peg_y, s.radius};
  place_free_body(peg_, p, peg_yaw);
  finish_reset();
}

void PegInsertionSide::build_recorded(const PegSize& s, std::array<double, 2> center,
                                      const std::array<double, 7>& box) {
  validate_peg_size(s, "recorded peg");
  size_ = s;
  rebuild(peg_body_mjcf(s, {0, -0.2, s.radius}, yaw_quat(kPi / 2)) +
          box_with_hole_mjcf(s, center, {box[0], box[1], box[2]}, {box[3], box[4], box[5], box[6]}));
  find_ids();
  mj_forward(model_.get(), data_.get());
}

std::array<double, 3> PegInsertionSide::peg_head_pos() const {
  const mjtNum* p = data()->site_xpos + 3 * peg_head_site_;
  return {p[0], p[1], p[2]};
}

std::array<double, 7> PegInsertionSide::hole_pose() const {
  // The hole site carries the box body's orientation.
  const mjtNum* p = data()->site_xpos + 3 * hole_site_;
  mjtNum q[4];
  mju_mat2Quat(q, data()->site_xmat + 9 * hole_site_);
  return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
}

std::array<double, 3> PegInsertionSide::in_hole_frame(const std::array<double, 3>& p) const {
  const mjtNum* o = data()->site_xpos + 3 * hole_site_;
  const mjtNum* R = data()->site_xmat + 9 * hole_site_;  // row-major, columns = hole axes in world
  const double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = R[c] * d[0] + R[3 + c] * d[1] + R[6 + c] * d[2];
  return out;
}

bool PegInsertionSide::aligned_with_hole() const {
  const auto head = in_hole_frame(peg_head_pos());
  const auto pp = peg_pose();
  const auto centre = in_hole_frame({pp[0], pp[1], pp[2]});
  return std::hypot(head[1], head[2]) < kPreInsertDist && std::hypot(centre[1], centre[2]) < kPreInsertDist;
}

std::vector<float> PegInsertionSide::observation() const {
  std::vector<float> o;
  o.reserve(obs_dim());
  robot_->append_agent_obs(model_.get(), data(), o);
  auto push = [&](const auto& v) {
    for (double x : v) o.push_back(static_cast<float>(x));
  };
  push(robot_->tcp_pose(data()));
  push(peg_pose());
  push(std::array<double, 3>{size_.half_length, size_.radius, size_.radius});
  push(hole_pose());
  o.push_back(static_cast<float>(size_.hole_radius()));
  return o;
}

std::map<std::string, bool> PegInsertionSide::evaluate() const {
  const bool grasped = is_grasped(model_.get(), data(), *robot_, peg_, kGraspMaxAngle);
  const bool pre_inserted = grasped && aligned_with_hole();
  const auto head = in_hole_frame(peg_head_pos());
  const double r = size_.hole_radius();
  const bool success = head[0] >= kSuccessDepth && std::fabs(head[1]) <= r && std::fabs(head[2]) <= r;
  return {{"is_grasped", grasped}, {"pre_inserted", pre_inserted}, {"success", success}};
}

}  // namespace ig::sim
