#include "sim/tasks/peg_geometry.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace ig::sim {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
void check_range(const std::string& source, const std::string& field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(source, field, num(v) + " is outside the physical bounds [" + num(lo) + ", " + num(hi) + "] m");
}
}  // namespace

void validate_peg_size(const PegSize& s, const std::string& source) {
  check_range(source, "peg_half_length", s.half_length, PegBounds::min_half_length, PegBounds::max_half_length);
  check_range(source, "peg_radius", s.radius, PegBounds::min_radius, PegBounds::max_radius);
  check_range(source, "hole_clearance", s.clearance, PegBounds::min_clearance, PegBounds::max_clearance);
  if (s.radius >= s.half_length)
    fail(source, "peg_radius", num(s.radius) + " must be smaller than peg_half_length " + num(s.half_length));
  // The hole may sit up to 0.5 (L - r) off the box centre; the walls on that
  // side must keep a positive thickness: 0.5 (L - r) < L - r - clearance.
  if (max_hole_offset(s) >= s.half_length - s.hole_radius())
    fail(source, "peg_radius",
         num(s.radius) + " leaves no wall around a hole of radius " + num(s.hole_radius()) +
             " in a box of half-size " + num(s.half_length) + " (need half_length - radius > 2 * clearance)");
}

double max_hole_offset(const PegSize& s) { return 0.5 * (s.half_length - s.radius); }

std::vector<BoxPart> box_with_hole_parts(double inner, double outer, double depth, std::array<double, 2> c) {
  const double thickness = 0.5 * (outer - inner);  // wall thickness with the hole centred
  const double hy = 0.5 * c[0], hz = 0.5 * c[1];   // shifting the hole by c moves each wall edge by c
  const double offset = thickness + inner;
  // Each wall spans from the hole's edge to the outer face, so the cavity is
  // exactly [c - inner, c + inner] in y and z. The z walls span the full width
  // and overlap the y walls at the corners (harmless for a static body).
  return {
      {{depth, thickness - hy, outer}, {0, offset + hy, 0}},
      {{depth, thickness + hy, outer}, {0, -offset + hy, 0}},
      {{depth, outer, thickness - hz}, {0, 0, offset + hz}},
      {{depth, outer, thickness + hz}, {0, 0, -offset + hz}},
  };
}

}  // namespace ig::sim

namespace ig::sim {

namespace {
std::string vec(const double* v, int n) {
  std::ostringstream s;
  s.precision(9);
  for (int i = 0; i < n; ++i) s << (i ? " " : "") << v[i];
  return s.str();
}
template <size_t N>
std::string vec(const std::array<double, N>& v) {
  return vec(v.data(), N);
}
}  // namespace

std::string peg_body_mjcf(const PegSize& s, std::array<double, 3> pos, std::array<double, 4> quat) {
  const double L = s.half_length, r = s.radius;
  std::ostringstream x;
  x.precision(9);
  x << "<body name=\"peg\" pos=\"" << vec(pos) << "\" quat=\"" << vec(quat) << "\">\n"
    << "  <freejoint name=\"peg_joint\"/>\n"
    // One collision box for the whole peg: no seam for the hole's rim to catch.
    << "  <geom name=\"peg\" type=\"box\" size=\"" << L << " " << r << " " << r
    << "\" density=\"1000\" friction=\"0.3 0.005 0.0001\" condim=\"4\" group=\"3\" rgba=\"1 1 1 1\"/>\n"
    << "  <geom name=\"peg_head\" type=\"box\" pos=\"" << L / 2 << " 0 0\" size=\"" << L / 2 << " " << r << " " << r
    << "\" contype=\"0\" conaffinity=\"0\" density=\"0\" rgba=\"0.85 0.15 0.1 1\"/>\n"
    << "  <geom name=\"peg_tail\" type=\"box\" pos=\"" << -L / 2 << " 0 0\" size=\"" << L / 2 << " " << r << " "
    << r << "\" contype=\"0\" conaffinity=\"0\" density=\"0\" rgba=\"0.15 0.35 0.85 1\"/>\n"
    << "  <site name=\"peg_head\" pos=\"" << L << " 0 0\" size=\"0.004\" rgba=\"1 1 0 1\"/>\n"
    << "</body>\n";
  return x.str();
}

std::string box_with_hole_mjcf(const PegSize& s, std::array<double, 2> center, std::array<double, 3> pos,
                               std::array<double, 4> quat) {
  // ManiSkill2: inner = hole radius, outer = depth = peg half-length.
  const auto parts = box_with_hole_parts(s.hole_radius(), s.half_length, s.half_length, center);
  std::ostringstream x;
  x.precision(9);
  x << "<body name=\"box_with_hole\" pos=\"" << vec(pos) << "\" quat=\"" << vec(quat) << "\">\n";
  for (size_t i = 0; i < parts.size(); ++i)
    x << "  <geom name=\"box_wall" << i << "\" type=\"box\" pos=\"" << vec(parts[i].pos) << "\" size=\""
      << vec(parts[i].half_size) << "\" friction=\"0.3 0.005 0.0001\" condim=\"4\" rgba=\"0.9 0.75 0.45 1\"/>\n";
  x << "  <site name=\"box_hole\" pos=\"0 " << center[0] << " " << center[1]
    << "\" size=\"0.004\" rgba=\"0 1 0 1\"/>\n"
    << "</body>\n";
  return x.str();
}

}  // namespace ig::sim
