#include "tests/support/test_data.h"

namespace edmc::test {

std::string TempDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(EDMC_TEST_TMP_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace edmc::test
