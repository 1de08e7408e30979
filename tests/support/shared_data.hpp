#pragma once
// Reference data lives in ../shared (or $TAUT_SHARED); tests that need it skip without it.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace taut::test {

inline std::string shared_dir() {
  if (const char* env = std::getenv("TAUT_SHARED"); env && *env) return env;
  return TAUT_DEFAULT_SHARED;
}

/// Path of a file under shared/data, or "" when it is absent.
inline std::string shared_data(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(shared_dir()) / "data" / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// A test-name-safe label for an atlas file name: "3_1.tsv" -> "K3_1", "2_2_1.tsv" -> "L2_2_1".
inline std::string atlas_label(const std::string& file) {
  const std::string stem = file.substr(0, file.find('.'));
  return (std::count(stem.begin(), stem.end(), '_') > 1 ? "L" : "K") + stem;
}

}  // namespace taut::test

#define TAUT_REQUIRE_SHARED(var, relative)                             \
  const std::string var = ::taut::test::shared_data(relative);         \
  if (var.empty())                                                     \
  GTEST_SKIP() << "reference data " << relative << " not found under " \
               << ::taut::test::shared_dir() << "/data (set TAUT_SHARED)"
