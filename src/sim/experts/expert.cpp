// run_expert: drives a task's scripted expert through one episode and
// records it in ManiSkill2's layout (sim/experts/expert.h).
#include "sim/experts/expert.h"

#include <memory>

#include "core/error.h"
#include "sim/experts/peg_insertion_expert.h"
#include "sim/experts/pick_cube_expert.h"
#include "sim/experts/stack_cube_expert.h"
#include "sim/experts/turn_faucet_expert.h"

namespace ig::sim {

namespace {

std::unique_ptr<ExpertPolicy> make_expert(Env& env, const ExpertStyle& style, uint64_t seed) {
  if (auto* p = dynamic_cast<PickCube*>(&env)) return std::make_unique<PickCubeExpert>(*p, style, seed);
  if (auto* s = dynamic_cast<StackCube*>(&env)) return std::make_unique<StackCubeExpert>(*s, style, seed);
  if (auto* p = dynamic_cast<PegInsertionSide*>(&env)) return std::make_unique<PegInsertionExpert>(*p, style, seed);
  if (auto* f = dynamic_cast<TurnFaucet*>(&env)) return std::make_unique<TurnFaucetExpert>(*f, style, seed);
  fail("task", "no scripted expert for task '" + env.task() + "'");
}

void append_row(Array<float>& a, const std::vector<float>& row) {
  if (a.shape.empty()) a.shape = {0, static_cast<int64_t>(row.size())};
  a.data.insert(a.data.end(), row.begin(), row.end());
  ++a.shape[0];
}

void append_frame(Array<uint8_t>& a, const Array<uint8_t>& img) {
  if (a.shape.empty()) a.shape = {0, img.dim(0), img.dim(1), 3};
  a.data.insert(a.data.end(), img.data.begin(), img.data.end());
  ++a.shape[0];
}

}  // namespace

std::vector<std::string> expert_styles(const std::string& task) {
  make_env(task);  // validates the name (ig::Error listing the known tasks)
  std::vector<std::string> out;
  for (const auto& s : expert_style_table()) out.push_back(s.name);
  return out;
}

std::vector<std::string> expert_phases(const std::string& task) {
  if (task == "PickCube") return PickCubeExpert::names();
  if (task == "StackCube") return StackCubeExpert::names();
  if (task == "PegInsertionSide") return PegInsertionExpert::names();
  if (task == "TurnFaucet") return TurnFaucetExpert::names();
  make_env(task);  // unknown task: ig::Error listing the known ones
  fail("task", "no scripted expert for task '" + task + "'");
}

ExpertRun run_expert(const std::string& task, const std::string& style_name, uint64_t seed,
                     const nlohmann::json& reset_kwargs, const RenderOptions* render) {
  const ExpertStyle& style = find_expert_style(style_name);
  auto env = make_env(task);
  env->reset(seed, reset_kwargs);
  auto expert = make_expert(*env, style, seed);

  ExpertRun run;
  Episode& ep = run.episode;
  ep.episode_seed = static_cast<int64_t>(seed);
  ep.reset_kwargs = reset_kwargs.is_object() ? reset_kwargs : nlohmann::json::object();
  ep.reset_kwargs["seed"] = seed;
  ep.style = style.name;
  append_row(ep.obs, env->observation());
  append_row(ep.env_states, env->get_state());
  if (render) append_frame(ep.frames, env->render(*render));

  std::map<std::string, bool> flags;
  float action[8];
  // ManiSkill2's demonstrations end at the first success. Ours end at the
  // first success once the expert has acted in its last phase, so every
  // phase of a successful episode appears in phase[] (a few steps past the
  // first success at most); otherwise at the step limit (failed).
  while (env->elapsed_steps() < env->max_episode_steps()) {
    expert->act(action);
    ep.phase.push_back(expert->phase());
    append_row(ep.actions, std::vector<float>(action, action + 8));
    append_row(ep.obs, env->step(action));
    append_row(ep.env_states, env->get_state());
    if (render) append_frame(ep.frames, env->render(*render));
    flags = env->evaluate();
    for (const auto& [name, v] : flags) ep.flags[name].push_back(v ? 1 : 0);
    ep.success.push_back(flags.at("success") ? 1 : 0);
    if (flags.at("success") && expert->in_last_phase()) break;
  }
  run.success = !flags.empty() && flags.at("success");
  ep.info = nlohmann::json::object();
  for (const auto& [name, v] : flags) ep.info[name] = v;
  ep.info["elapsed_steps"] = env->elapsed_steps();
  return run;
}

nlohmann::json env_info(const std::string& task) {
  auto env = make_env(task);
  auto* menv = dynamic_cast<MujocoEnv*>(env.get());
  return {{"env_id", env->env_id()},
          {"max_episode_steps", env->max_episode_steps()},
          {"env_kwargs", {{"obs_mode", "state"}, {"control_mode", "pd_joint_delta_pos"}}},
          {"expert_phases", expert_phases(task)},
          {"expert_styles", expert_styles(task)},
          {"obs_dim", env->obs_dim()},
          {"env_state_dim", menv ? menv->state_dim() : 0}};
}

}  // namespace ig::sim
