// Where tests find data, and a skip for tests that need ../shared/data.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "codec/geometry/mesh.h"

namespace edmc::test {

inline std::string SharedData(const std::string& rel) { return std::string(EDMC_SHARED_DATA_DIR) + "/" + rel; }
inline std::string Asset(const std::string& rel) { return std::string(EDMC_ASSETS_DIR) + "/" + rel; }
// A fresh folder for one test's outputs, emptied first.
std::string TempDir(const std::string& name);
// ReadMesh (validated, cleaned), or an empty mesh if it fails, which the calling test reports.
Mesh ReadMeshOrEmpty(const std::string& path);

}  // namespace edmc::test

// Skips the current test with a clear message when ../shared/data/<rel> is absent.
#define EDMC_REQUIRE_SHARED_DATA(rel)                                                  \
  do {                                                                                 \
    if (!std::filesystem::exists(::edmc::test::SharedData(rel)))                       \
      GTEST_SKIP() << "shared data " << ::edmc::test::SharedData(rel)                  \
                   << " is absent; this test needs ../shared/data beside the project"; \
  } while (0)
