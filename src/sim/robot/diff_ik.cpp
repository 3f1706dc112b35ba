#include "sim/robot/diff_ik.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ig::sim {

double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

std::array<double, 4> top_down_quat(double yaw) {
  return {0.0, std::cos(yaw / 2), std::sin(yaw / 2), 0.0};
}

double hand_yaw(const mjData* d, const PandaRobot& robot) {
  const mjtNum* R = d->xmat + 9 * robot.hand_body;
  return std::atan2(R[3], R[0]);  // column 0 (hand x) in the world
}

namespace {

// Solves the 6x6 SPD system A y = b in place (Cholesky).
void solve6(double A[36], double b[6]) {
  mju_cholFactor(A, 6, 0);
  mju_cholSolve(b, A, b, 6);
}

void cap(double* v, int n, double max_norm) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  s = std::sqrt(s);
  if (s > max_norm)
    for (int i = 0; i < n; ++i) v[i] *= max_norm / s;
}

}  // namespace

std::array<double, 7> ik_step(const mjModel* m, const mjData* d, const PandaRobot& robot, const double target_pos[3],
                              const double target_quat[4], const IkLimits& lim) {
  const int nv = m->nv;
  std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
  mj_jacSite(m, d, jacp.data(), jacr.data(), robot.tcp_site);
  double J[6][7];
  for (int c = 0; c < 7; ++c) {
    int dof = robot.dof_adr[c];
    for (int r = 0; r < 3; ++r) {
      J[r][c] = jacp[r * nv + dof];
      J[3 + r][c] = jacr[r * nv + dof];
    }
  }
  // Pose error: position, and the world-frame rotation vector of
  // q_target * conj(q_current) (the shorter way round).
  double e[6];
  for (int k = 0; k < 3; ++k) e[k] = target_pos[k] - d->site_xpos[3 * robot.tcp_site + k];
  mjtNum qcur[4], qinv[4], qerr[4], qt[4] = {target_quat[0], target_quat[1], target_quat[2], target_quat[3]};
  mju_copy4(qcur, d->xquat + 4 * robot.hand_body);
  mju_negQuat(qinv, qcur);
  mju_mulQuat(qerr, qt, qinv);
  if (qerr[0] < 0) mju_scl(qerr, qerr, -1, 4);
  mjtNum rv[3];
  mju_quat2Vel(rv, qerr, 1.0);
  for (int k = 0; k < 3; ++k) e[3 + k] = rv[k];
  const double an = std::sqrt(lim.free_rot_axis[0] * lim.free_rot_axis[0] + lim.free_rot_axis[1] * lim.free_rot_axis[1] +
                              lim.free_rot_axis[2] * lim.free_rot_axis[2]);
  if (an > 0) {
    // Project the rotational error and Jacobian rows onto the plane
    // orthogonal to the free axis.
    double a[3] = {lim.free_rot_axis[0] / an, lim.free_rot_axis[1] / an, lim.free_rot_axis[2] / an};
    double ea = a[0] * e[3] + a[1] * e[4] + a[2] * e[5];
    for (int k = 0; k < 3; ++k) e[3 + k] -= ea * a[k];
    for (int c = 0; c < 7; ++c) {
      double ja = a[0] * J[3][c] + a[1] * J[4][c] + a[2] * J[5][c];
      for (int k = 0; k < 3; ++k) J[3 + k][c] -= ja * a[k];
    }
  }
  cap(e, 3, lim.max_lin);
  cap(e + 3, 3, lim.max_ang);
  // dq = J^T (J J^T + lambda^2 I)^-1 e
  double A[36], y[6];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      double s = 0;
      for (int k = 0; k < 7; ++k) s += J[r][k] * J[c][k];
      A[6 * r + c] = s + (r == c ? lim.damping * lim.damping : 0.0);
    }
    y[r] = e[r];
  }
  // The null-space projector uses an (almost) undamped pseudo-inverse: a
  // damped one leaks the posture pull into the task near singular reach
  // and stalls the TCP millimetres short of its target.
  double A2[36];
  std::copy(A, A + 36, A2);
  for (int r = 0; r < 6; ++r) A2[7 * r] += 1e-8 - lim.damping * lim.damping;
  solve6(A, y);
  std::array<double, 7> dq{};
  for (int k = 0; k < 7; ++k)
    for (int r = 0; r < 6; ++r) dq[k] += J[r][k] * y[r];
  // Null space: z = null_gain * (rest - q); dq += z - J^T (JJ^T)^-1 J z.
  const double rest[7] = {0, M_PI / 8, 0, -M_PI * 5 / 8, 0, M_PI * 3 / 4, M_PI / 4};
  double z[7], Jz[6];
  for (int k = 0; k < 7; ++k) z[k] = lim.null_gain * (rest[k] - d->qpos[robot.qpos_adr[k]]);
  for (int r = 0; r < 6; ++r) {
    Jz[r] = 0;
    for (int k = 0; k < 7; ++k) Jz[r] += J[r][k] * z[k];
  }
  solve6(A2, Jz);
  for (int k = 0; k < 7; ++k) {
    double p = 0;
    for (int r = 0; r < 6; ++r) p += J[r][k] * Jz[r];
    dq[k] += z[k] - p;
  }
  return dq;
}

}  // namespace ig::sim
