#include "sim/world/mujoco_model.h"

#include <cstring>
#include <mutex>

#include "core/error.h"

namespace ig::sim {

ModelPtr load_model_from_xml(const std::string& xml, const std::string& name) {
  // MuJoCo's XML compiler keeps global parser state; Envs are built from
  // several threads at once (parallel demo generation), so serialise it.
  static std::mutex compile_mutex;
  std::lock_guard<std::mutex> lock(compile_mutex);
  // mjVFS is large (fixed-size tables); keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = name + ".xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0)
    fail(name, "mjcf", "cannot create the in-memory model file");
  int idx = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1024] = {0};
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) fail(name, "mjcf", std::string("MuJoCo cannot compile the scene: ") + err);
  return ModelPtr(m);
}

int require_id(const mjModel* m, int type, const std::string& name) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) fail("model", name, "no such element in the scene");
  return id;
}

}  // namespace ig::sim
