#pragma once
// The shared body of every task: a compiled scene with the Panda, the
// pd_joint_delta_pos control step, exact state save/restore, agent
// observations and rendering. A task subclass adds its objects (MJCF),
// its seeded reset, task observations, flags and task state (e.g. goal).
//
// Exact replay: at every control-step boundary the simulator state
// (qpos, qvel, ctrl, warm-start accelerations) is rounded to float32, the
// precision of stored env_states, so set_state(get_state()) followed by the
// same actions reproduces the same observations bit for bit.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/world/env.h"
#include "sim/world/mujoco_model.h"
#include "sim/rendering/offscreen_renderer.h"
#include "sim/robot/panda_robot.h"

namespace ig::sim {

class MujocoEnv : public Env {
 public:
  std::vector<float> step(const float* action) override;
  std::vector<float> get_state() const override;
  void set_state(const std::vector<float>& state) override;
  Array<uint8_t> render(const RenderOptions& opt = {}) override;
  const mjModel_* model() const override { return model_.get(); }
  mjData_* data() override { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  const PandaRobot& robot() const { return *robot_; }
  int state_dim() const;
  // Recomputes everything derived from the state (positions, contacts,
  // contact forces, actuator forces with gravity compensation) without
  // advancing time. Called after every step, reset and set_state.
  void forward();

 protected:
  MujocoEnv(const std::string& task_name, const std::string& task_bodies_xml);

  // Common reset: clears the simulation and puts the robot in its seeded
  // start pose; the task then places its objects and calls finish_reset().
  void begin_reset(std::mt19937_64& rng);
  void finish_reset();
  // Check reset_kwargs: only "seed" and the keys in `allowed` are accepted.
  // Tasks whose geometry is drawn per episode (peg sizes, faucet models)
  // recompile their scene here at reset; the renderer follows the new model.
  void rebuild(const std::string& task_bodies_xml);
  void check_reset_kwargs(const nlohmann::json& kw, const std::vector<std::string>& allowed) const;

  // Free-joint objects: set a body's pose (xyz, yaw about z) at rest.
  void place_free_body(int body, const double pos[3], double yaw);
  std::array<double, 7> body_pose(int body) const;  // xyz + quat wxyz

  // Task state beyond MuJoCo's (e.g. PickCube's goal), saved in env_states.
  virtual int task_state_dim() const { return 0; }
  virtual void write_task_state(float* out) const {}
  virtual void read_task_state(const float* in) {}

  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<PandaRobot> robot_;

 private:
  void round_state_to_float();
  std::unique_ptr<OffscreenRenderer> renderer_;
};

}  // namespace ig::sim
