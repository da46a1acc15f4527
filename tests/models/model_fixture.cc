#include "model_fixture.h"

namespace csb::test {

ModelPtr LoadModel(std::string_view file, std::string* error) {
  const std::string path = std::string(CSB_MODEL_DIR) + "/" + std::string(file);
  return LoadMjModel(path, error);
}

int Id(const mjModel* m, mjtObj type, std::string_view name) {
  return mj_name2id(m, type, std::string(name).c_str());
}

int WarningCount(const mjData* d) {
  int count = 0;
  for (int i = 0; i < mjNWARNING; ++i) count += d->warning[i].number;
  return count;
}

}  // namespace csb::test
