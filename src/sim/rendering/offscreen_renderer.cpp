#include "sim/rendering/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace ig::sim {

namespace {
// mjr_makeContext loads OpenGL entry points into process-wide tables;
// contexts made on several threads at once are serialised.
std::mutex& gl_setup_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

struct OffscreenRenderer::Gl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's own (unused) window buffer
  int buf_w = 0, buf_h = 0;
  const mjModel* model = nullptr;  // the model the mjrContext was made for
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  bool made = false;
};

OffscreenRenderer::OffscreenRenderer() : gl_(new Gl) {}

OffscreenRenderer::~OffscreenRenderer() {
  std::lock_guard<std::mutex> lock(gl_setup_mutex());
  if (gl_->made) {
    OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, gl_->buf_w, gl_->buf_h);
    mjr_freeContext(&gl_->con);
    mjv_freeScene(&gl_->scn);
  }
  if (gl_->ctx) OSMesaDestroyContext(gl_->ctx);
  delete gl_;
}

void OffscreenRenderer::ensure_context(mjModel* m, int width, int height) {
  std::lock_guard<std::mutex> lock(gl_setup_mutex());
  if (!gl_->ctx) {
    gl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!gl_->ctx) fail("render", "osmesa", "OSMesaCreateContextExt failed (no software OpenGL)");
    gl_->buf_w = gl_->buf_h = 64;
    gl_->buffer.assign(static_cast<size_t>(gl_->buf_w) * gl_->buf_h * 4, 0);
  }
  if (!OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, gl_->buf_w, gl_->buf_h))
    fail("render", "osmesa", "OSMesaMakeCurrent failed");
  bool fits = gl_->made && gl_->model == m && gl_->con.offWidth >= width && gl_->con.offHeight >= height;
  if (fits) return;
  if (gl_->made) {
    mjr_freeContext(&gl_->con);
    mjv_freeScene(&gl_->scn);
  }
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, height);
  mjv_defaultScene(&gl_->scn);
  mjv_defaultCamera(&gl_->cam);
  mjv_defaultOption(&gl_->opt);
  mjr_defaultContext(&gl_->con);
  mjv_makeScene(m, &gl_->scn, 2000);
  mjr_makeContext(m, &gl_->con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  if (gl_->con.currentBuffer != mjFB_OFFSCREEN) fail("render", "osmesa", "no offscreen framebuffer");
  gl_->model = m;
  gl_->made = true;
}

void OffscreenRenderer::forget_model() { gl_->model = nullptr; }

Array<uint8_t> OffscreenRenderer::render(mjModel* m, mjData* d, const std::string& camera, int width, int height) {
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096)
    fail("render", "resolution", "width and height must be in 1..4096, got " + std::to_string(width) + "x" +
                                     std::to_string(height));
  int cam_id = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  if (cam_id < 0) {
    std::string known;
    for (int i = 0; i < m->ncam; ++i) known += std::string(i ? ", " : "") + mj_id2name(m, mjOBJ_CAMERA, i);
    fail("render", "camera", "unknown camera '" + camera + "' (known: " + known + ")");
  }
  ensure_context(m, width, height);
  gl_->cam.type = mjCAMERA_FIXED;
  gl_->cam.fixedcamid = cam_id;
  mjrRect viewport = {0, 0, width, height};
  mjv_updateScene(m, d, &gl_->opt, nullptr, &gl_->cam, mjCAT_ALL, &gl_->scn);
  mjr_render(viewport, &gl_->scn, &gl_->con);
  std::vector<unsigned char> bottom_up(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &gl_->con);
  // OpenGL rows come bottom-up; frames are stored top row first.
  Array<uint8_t> img({height, width, 3});
  const size_t row = static_cast<size_t>(width) * 3;
  for (int r = 0; r < height; ++r) std::memcpy(img.data.data() + r * row, bottom_up.data() + (height - 1 - r) * row, row);
  return img;
}

}  // namespace ig::sim
