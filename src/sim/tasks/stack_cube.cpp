#include "sim/tasks/stack_cube.h"

#include <cmath>
#include <sstream>

#include "sim/robot/grasp_check.h"

namespace ig::sim {

namespace {

std::string cube_xml(const char* name, const char* rgba) {
  std::ostringstream s;
  const double h = StackCube::kHalfSize;
  s << "<body name=\"" << name << "\" pos=\"0 0 " << h << "\"><freejoint/><geom name=\"" << name
    << "\" class=\"object\" type=\"box\" size=\"" << h << " " << h << " " << h << "\" rgba=\"" << rgba
    << "\"/></body>\n";
  return s.str();
}

}  // namespace

StackCube::StackCube() : MujocoEnv("StackCube", cube_xml("cubeA", "1 0 0 1") + cube_xml("cubeB", "0 1 0 1")) {
  cube_a_ = require_id(model_.get(), mjOBJ_BODY, "cubeA");
  cube_b_ = require_id(model_.get(), mjOBJ_BODY, "cubeB");
}

void StackCube::reset(uint64_t seed, const nlohmann::json& reset_kwargs) {
  check_reset_kwargs(reset_kwargs, {});
  std::mt19937_64 rng(seed);
  begin_reset(rng);
  // ManiSkill2: a centre xy ~ U(+-0.1); both cubes sampled in the region
  // [-0.1, 0.1] x [-0.2, 0.2] around it, at least 2 radii apart
  // (radius = |half_size_xy| + 0.001), up to 100 tries each; random yaw.
  std::uniform_real_distribution<double> u(-0.1, 0.1), ry(-0.2, 0.2), yaw(0, 2 * M_PI);
  const double cx = u(rng), cy = u(rng);
  const double radius = std::sqrt(2.0) * kHalfSize + 0.001;
  double a[2] = {u(rng), ry(rng)}, b[2] = {0, 0};
  for (int i = 0; i < 100; ++i) {
    b[0] = u(rng);
    b[1] = ry(rng);
    if (std::hypot(b[0] - a[0], b[1] - a[1]) > 2 * radius) break;
  }
  double pa[3] = {cx + a[0], cy + a[1], kHalfSize}, pb[3] = {cx + b[0], cy + b[1], kHalfSize};
  place_free_body(cube_a_, pa, yaw(rng));
  place_free_body(cube_b_, pb, yaw(rng));
  finish_reset();
}

std::vector<float> StackCube::observation() const {
  std::vector<float> o;
  o.reserve(obs_dim());
  robot_->append_agent_obs(model_.get(), data(), o);
  auto tcp = robot_->tcp_pose(data());
  auto pa = body_pose(cube_a_), pb = body_pose(cube_b_);
  for (double v : tcp) o.push_back(static_cast<float>(v));
  for (double v : pa) o.push_back(static_cast<float>(v));
  for (double v : pb) o.push_back(static_cast<float>(v));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(pa[k] - tcp[k]));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(pb[k] - tcp[k]));
  for (int k = 0; k < 3; ++k) o.push_back(static_cast<float>(pb[k] - pa[k]));
  return o;
}

std::map<std::string, bool> StackCube::evaluate() const {
  auto pa = body_pose(cube_a_), pb = body_pose(cube_b_);
  double xy = std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
  bool on = xy <= kXyThresh && std::fabs(pa[2] - pb[2] - 2 * kHalfSize) <= kZThresh;
  // Body velocity of A (cvel: angular then linear, at the subtree com;
  // for a single free body that is its own centre).
  mjtNum vel[6];
  mj_objectVelocity(model_.get(), data(), mjOBJ_BODY, cube_a_, vel, 0);
  double ang = std::sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
  double lin = std::sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]);
  bool a_static = lin <= kStaticLin && ang <= kStaticAng;
  bool grasped = is_grasped(model_.get(), data(), *robot_, cube_a_, kGraspMaxAngle);
  return {{"is_cubeA_grasped", grasped}, {"is_cubeA_on_cubeB", on}, {"is_cubeA_static", a_static},
          {"success", on && a_static && !grasped}};
}

}  // namespace ig::sim
