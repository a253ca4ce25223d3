// A fresh, empty folder for one test, under the system's temporary folder.
#pragma once

#include <atomic>
#include <filesystem>
#include <random>
#include <string>

namespace omokage::testing {

/// Created on construction (named after `tag`, unique per process and call), removed
/// with everything in it on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test") {
    static std::atomic<int> counter{0};
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("omokage-" + tag + "-" + std::to_string(seed()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path of `name` inside the folder.
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  std::string operator/(const std::string& name) const { return File(name); }

 private:
  std::filesystem::path path_;
};

}  // namespace omokage::testing
