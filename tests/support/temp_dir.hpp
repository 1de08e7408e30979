#pragma once
// A fresh, empty folder under the system's temporary directory for one test.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace taut::test {

/// temp/taut-NAME-PID, emptied and created.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d =
      std::filesystem::temp_directory_path() / ("taut-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace taut::test
