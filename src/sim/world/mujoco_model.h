#pragma once
// Owning handles for MuJoCo models and data, and loading a model from an
// MJCF string (through MuJoCo's virtual file system, nothing on disk).
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace ig::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text; a compile error is an ig::Error naming `name`.
ModelPtr load_model_from_xml(const std::string& xml, const std::string& name);

// mj_name2id that throws when the name is missing (a model bug).
int require_id(const mjModel* m, int type, const std::string& name);

}  // namespace ig::sim
