#include "base/output_paths.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "base/errors.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Refuse(const std::string& flag, const std::string& path, const std::string& why) {
  throw InputError(flag + " '" + path + "': " + why);
}

// The nearest folder on the path of `target` that exists (the one a writer would create the
// rest in) must be a writable folder.
void CheckNearestFolder(const fs::path& target, const std::string& flag, const std::string& path) {
  std::error_code error;
  fs::path folder = fs::absolute(target, error).parent_path();
  while (!fs::exists(folder, error) && folder.has_relative_path()) folder = folder.parent_path();
  if (!fs::is_directory(folder, error)) {
    Refuse(flag, path, "'" + folder.string() + "' is a file, not a folder");
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    Refuse(flag, path, "the folder '" + folder.string() + "' is not writable");
  }
}

}  // namespace

void CheckOutputPaths(const std::vector<OutputPath>& outputs) {
  std::vector<fs::path> resolved;
  for (const OutputPath& output : outputs) {
    const std::string& path = output.path;
    const fs::path target(path);
    if (path.empty() || !target.has_filename()) {
      Refuse(output.flag, path, "expected a file name");
    }
    std::error_code error;
    const fs::file_status status = fs::status(target, error);
    if (fs::is_directory(status)) Refuse(output.flag, path, "is a folder; expected a file name");
    if (fs::exists(status) && !fs::is_regular_file(status)) {
      Refuse(output.flag, path, "exists and is not a regular file");
    }
    CheckNearestFolder(target, output.flag, path);
    const fs::path canonical = fs::weakly_canonical(fs::absolute(target), error);
    for (size_t k = 0; k < resolved.size(); ++k) {
      if (resolved[k] == canonical) {
        Refuse(output.flag, path,
               "is also the path of " + outputs[k].flag + "; each output needs its own file");
      }
    }
    resolved.push_back(canonical);
  }
}

void CheckOutputFolder(const std::string& path, const std::string& flag) {
  const fs::path folder(path.empty() ? "." : path);
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error)) {
    Refuse(flag, path, "is a file; expected a folder");
  }
  // The folder itself when it exists, else the nearest one above it.
  CheckNearestFolder(folder / "x", flag, path);
}

}  // namespace formation
