// A temporary folder for one test (or one fixture): made fresh and unique with mkdtemp under
// the test temp directory (gtest's TempDir(): $TEST_TMPDIR or /tmp), removed with everything in
// it when the owner goes out of scope, also when the test fails.
#ifndef FORMATION_TESTS_SUPPORT_TEMP_DIR_H_
#define FORMATION_TESTS_SUPPORT_TEMP_DIR_H_

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace formation::testing {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "formation_test") {
    std::string pattern =
        (std::filesystem::path(::testing::TempDir()) / (prefix + ".XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // A path inside the folder, as a string.
  std::string Path(const std::string& name) const { return (path_ / name).string(); }
  std::string operator/(const std::string& name) const { return Path(name); }
  // Number of entries in the folder, recursively.
  int CountFiles() const {
    int n = 0;
    for (auto it = std::filesystem::recursive_directory_iterator(path_);
         it != std::filesystem::recursive_directory_iterator(); ++it) {
      ++n;
    }
    return n;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_TEMP_DIR_H_
