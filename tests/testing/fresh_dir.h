// An empty folder under the test temporary directory, named by the caller (unique per test).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace aprl {

inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace aprl
