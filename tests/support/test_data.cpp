#include "tests/support/test_data.h"

#include "codec/io/mesh_io.h"

namespace edmc::test {

std::string TempDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(EDMC_TEST_TMP_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

Mesh ReadMeshOrEmpty(const std::string& path) {
  Expected<Mesh> m = ReadMesh(path);
  return m.ok() ? std::move(m).value() : Mesh{};
}

}  // namespace edmc::test
