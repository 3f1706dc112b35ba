#include "sim/tasks/pick_cube.h"

#include <cmath>
#include <sstream>

#include "sim/robot/grasp_check.h"

namespace ig::sim {

namespace {

std::string bodies_xml() {
  std::ostringstream s;
  s << "<body name=\"cube\" pos=\"0 0 " << PickCube::kHalfSize << "\"><freejoint name=\"cube_joint\"/>"
    << "<geom name=\"cube\" class=\"object\" type=\"box\" size=\"" << PickCube::kHalfSize << " "
    << PickCube::kHalfSize << " " << PickCube::kHalfSize << "\" rgba=\"1 0 0 1\"/></body>\n"
    // The goal: a green sphere, visual only (no collision, no mass).
    << "<body name=\"goal\" mocap=\"true\" pos=\"0 0 0.2\"><geom class=\"marker\" type=\"sphere\" size=\""
    << PickCube::kGoalThresh << "\" rgba=\"0 1 0 0.5\"/></body>\n";
  return s.str();
}

}  // namespace

PickCube::PickCube() : MujocoEnv("PickCube", bodies_xml()) {
  cube_ = require_id(model_.get(), mjOBJ_BODY, "cube");
  goal_mocap_ = model_->body_mocapid[require_id(model_.get(), mjOBJ_BODY, "goal")];
}

void PickCube::reset(uint64_t seed, const nlohmann::json& reset_kwargs) {
  check_reset_kwargs(reset_kwargs, {});
  std::mt19937_64 rng(seed);
  begin_reset(rng);
  std::uniform_real_distribution<double> u(-0.1, 0.1), yaw(0, 2 * M_PI), height(0, 0.5);
  // ManiSkill2 order: cube xy, yaw, then the goal (>= 5 cm from the cube,
  // at most 100 tries, the last one kept).
  double p[3] = {u(rng), u(rng), kHalfSize};
  place_free_body(cube_, p, yaw(rng));
  for (int i = 0; i < 100; ++i) {
    goal_ = {u(rng), u(rng), p[2] + height(rng)};
    double dx = goal_[0] - p[0], dy = goal_[1] - p[1], dz = goal_[2] - p[2];
    if (std::sqrt(dx * dx + dy * dy + dz * dz) > kMinGoalDist) break;
  }
  for (double& g : goal_) g = static_cast<float>(g);
  show_goal();
  finish_reset();
}

void PickCube::show_goal() {
  for (int k = 0; k < 3; ++k) data_->mocap_pos[3 * goal_mocap_ + k] = goal_[k];
}

void PickCube::write_task_state(float* out) const {
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(goal_[k]);
}

void PickCube::read_task_state(const float* in) {
  for (int k = 0; k < 3; ++k) goal_[k] = in[k];
  show_goal();
}

std::vector<float> PickCube::observation() const {
  std::vector<float> o;
  o.reserve(obs_dim());
  robot_->append_agent_obs(model_.get(), data(), o);
  auto tcp = robot_->tcp_pose(data());
  auto obj = body_pose(cube_);
  for (double v : tcp) o.push_back(static_cast<float>(v));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(goal_[k]));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(goal_[k] - tcp[k]));
  for (double v : obj) o.push_back(static_cast<float>(v));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(obj[k] - tcp[k]));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(goal_[k] - obj[k]));
  return o;
}

std::map<std::string, bool> PickCube::evaluate() const {
  auto obj = body_pose(cube_);
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += (goal_[k] - obj[k]) * (goal_[k] - obj[k]);
  bool placed = std::sqrt(d2) <= kGoalThresh;
  bool is_static = robot_->is_static(data());
  bool grasped = is_grasped(model_.get(), data(), *robot_, cube_, kGraspMaxAngle);
  return {{"is_obj_placed", placed}, {"is_robot_static", is_static}, {"is_grasped", grasped},
          {"success", placed && is_static}};
}

}  // namespace ig::sim
