#pragma once
// A simulated ManiSkill2-style task: the Panda arm under pd_joint_delta_pos
// control in a MuJoCo scene (docs/sim.md). One Env per thread; Envs share
// nothing, so several can run in parallel.
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/array.h"

struct mjModel_;
struct mjData_;

namespace ig::sim {

struct RenderOptions {
  int width = 128, height = 128;
  std::string camera = "base_camera";  // or "side_camera"
};

class Env {
 public:
  virtual ~Env() = default;

  virtual std::string task() const = 0;    // "PickCube"
  std::string env_id() const { return task() + "-v0"; }
  virtual int obs_dim() const = 0;         // 51 for PickCube, 55 StackCube, ...
  int action_dim() const { return 8; }
  int max_episode_steps() const { return 200; }

  // Seeded reset: the same seed (and reset_kwargs) gives the same scene.
  // reset_kwargs may carry task options (e.g. a faucet model id, a split's
  // sizes); unknown keys are an ig::Error.
  virtual void reset(uint64_t seed, const nlohmann::json& reset_kwargs = nlohmann::json::object()) = 0;
  // One 20 Hz control step (25 physics steps at 500 Hz); action in [-1,1]^8
  // (clipped). Returns the observation after the step.
  virtual std::vector<float> step(const float* action) = 0;
  virtual std::vector<float> observation() const = 0;
  // Task flags for the current state, ManiSkill2 names (is_grasped,
  // is_robot_static, success, ...). Always includes "success".
  virtual std::map<std::string, bool> evaluate() const = 0;
  int elapsed_steps() const { return elapsed_steps_; }

  // Full simulator state (qpos, qvel, act, ...) as flat floats, for
  // env_states and replay; set_state restores it exactly.
  virtual std::vector<float> get_state() const = 0;
  virtual void set_state(const std::vector<float>& state) = 0;

  // Offscreen RGB frame [H, W, 3], top row first (OSMesa; a context is made
  // lazily per Env).
  virtual Array<uint8_t> render(const RenderOptions& opt = {}) = 0;

  // Raw MuJoCo access for experts and benchmarks.
  virtual const mjModel_* model() const = 0;
  virtual mjData_* data() = 0;

 protected:
  int elapsed_steps_ = 0;
};

// Known tasks: PickCube, StackCube (PegInsertionSide, TurnFaucet later).
// Unknown name -> ig::Error listing the known ones.
std::unique_ptr<Env> make_env(const std::string& task);
std::vector<std::string> task_names();

}  // namespace ig::sim
