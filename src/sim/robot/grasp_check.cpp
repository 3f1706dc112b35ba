#include "sim/robot/grasp_check.h"

#include <algorithm>
#include <cmath>

namespace ig::sim {

std::array<std::array<double, 3>, 2> finger_contact_forces(const mjModel* m, const mjData* d,
                                                            const PandaRobot& robot, int object_body) {
  std::array<std::array<double, 3>, 2> out{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    for (int k = 0; k < 2; ++k) {
      // MuJoCo's contact force acts on geom2 along the frame's normal (row
      // 0, from geom1 to geom2), and on geom1 with the opposite sign.
      double sign = 0;
      if (b1 == robot.finger_body[k] && b2 == object_body) sign = -1;
      if (b2 == robot.finger_body[k] && b1 == object_body) sign = 1;
      if (sign == 0) continue;
      mjtNum local[6];
      mj_contactForce(m, d, c, local);
      for (int r = 0; r < 3; ++r)
        for (int a = 0; a < 3; ++a) out[k][a] += sign * local[r] * con.frame[3 * r + a];
    }
  }
  return out;
}

bool is_grasped(const mjModel* m, const mjData* d, const PandaRobot& robot, int object_body, double max_angle_deg) {
  auto forces = finger_contact_forces(m, d, robot, object_body);
  for (int k = 0; k < 2; ++k) {
    // Opening direction: the finger's slide axis in the world (positive
    // joint motion opens the hand).
    int j = m->body_jntadr[robot.finger_body[k]];
    const mjtNum* R = d->xmat + 9 * robot.finger_body[k];
    const mjtNum* ax = m->jnt_axis + 3 * j;
    double dir[3];
    for (int r = 0; r < 3; ++r) dir[r] = R[3 * r] * ax[0] + R[3 * r + 1] * ax[1] + R[3 * r + 2] * ax[2];
    const auto& f = forces[k];
    double fn = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (fn < kGraspMinForce) return false;
    double cosang = (f[0] * dir[0] + f[1] * dir[1] + f[2] * dir[2]) / fn;
    double angle = std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / M_PI;
    if (angle > max_angle_deg) return false;
  }
  return true;
}

}  // namespace ig::sim
