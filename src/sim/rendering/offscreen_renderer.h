#pragma once
// Offscreen RGB rendering of a MuJoCo scene through an OSMesa (software
// OpenGL) context. One renderer per Env; the context is made current on the
// calling thread for each frame, so Envs on different threads render
// independently. Any resolution: the offscreen buffer grows on demand.
#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>

#include "data/array.h"

namespace ig::sim {

class OffscreenRenderer {
 public:
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Frame [height, width, 3], top row first, from the named camera. The
  // model's offscreen size is raised if needed (visual-only fields).
  Array<uint8_t> render(mjModel* m, mjData* d, const std::string& camera, int width, int height);
  // The next frame remakes the MuJoCo render context even if a new model
  // reuses the old one's address (scenes recompiled per episode).
  void forget_model();

 private:
  void ensure_context(mjModel* m, int width, int height);
  struct Gl;
  Gl* gl_ = nullptr;
};

}  // namespace ig::sim
