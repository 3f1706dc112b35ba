#include "sim/robot/panda_robot.h"

#include <cmath>

#include "sim/world/mujoco_model.h"

namespace ig::sim {

PandaRobot::PandaRobot(const mjModel* m) {
  for (int i = 0; i < panda::kDof; ++i) {
    int j = require_id(m, mjOBJ_JOINT, panda::joint_name(i));
    qpos_adr[i] = m->jnt_qposadr[j];
    dof_adr[i] = m->jnt_dofadr[j];
    actuator[i] = require_id(m, mjOBJ_ACTUATOR, "act_" + panda::joint_name(i));
  }
  tcp_site = require_id(m, mjOBJ_SITE, panda::kTcpSite);
  hand_body = require_id(m, mjOBJ_BODY, panda::kHandBody);
  base_body = require_id(m, mjOBJ_BODY, "panda_link0");
  finger_body = {require_id(m, mjOBJ_BODY, panda::kLeftFinger), require_id(m, mjOBJ_BODY, panda::kRightFinger)};
  for (int g = 0; g < m->ngeom; ++g)
    for (int k = 0; k < 2; ++k)
      if (m->geom_bodyid[g] == finger_body[k]) finger_geoms[k].push_back(g);
}

void PandaRobot::set_start_pose(const mjModel* m, mjData* d, std::mt19937_64& rng, double noise) const {
  const double rest[panda::kArmDof] = {0, M_PI / 8, 0, -M_PI * 5 / 8, 0, M_PI * 3 / 4, M_PI / 4};
  std::normal_distribution<double> n(0.0, noise);
  for (int i = 0; i < panda::kArmDof; ++i) d->qpos[qpos_adr[i]] = rest[i] + n(rng);
  for (int i = panda::kArmDof; i < panda::kDof; ++i) d->qpos[qpos_adr[i]] = panda::kFingerMax;
  for (int i = 0; i < panda::kDof; ++i) {
    d->qvel[dof_adr[i]] = 0;
    d->ctrl[actuator[i]] = d->qpos[qpos_adr[i]];
  }
}

void PandaRobot::compensate_gravity(const mjModel* m, mjData* d) const {
  for (int i = 0; i < panda::kArmDof; ++i) d->qfrc_applied[dof_adr[i]] = d->qfrc_bias[dof_adr[i]];
}

void PandaRobot::append_agent_obs(const mjModel* m, const mjData* d, std::vector<float>& out) const {
  for (int i = 0; i < panda::kDof; ++i) out.push_back(static_cast<float>(d->qpos[qpos_adr[i]]));
  for (int i = 0; i < panda::kDof; ++i) out.push_back(static_cast<float>(d->qvel[dof_adr[i]]));
  for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(d->xpos[3 * base_body + k]));
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<float>(d->xquat[4 * base_body + k]));
}

std::array<double, 7> PandaRobot::tcp_pose(const mjData* d) const {
  std::array<double, 7> p{};
  for (int k = 0; k < 3; ++k) p[k] = d->site_xpos[3 * tcp_site + k];
  for (int k = 0; k < 4; ++k) p[3 + k] = d->xquat[4 * hand_body + k];
  return p;
}

bool PandaRobot::is_static(const mjData* d, double thresh) const {
  for (int i = 0; i < panda::kArmDof; ++i)
    if (std::fabs(d->qvel[dof_adr[i]]) > thresh) return false;
  return true;
}

}  // namespace ig::sim
