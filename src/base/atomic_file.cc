#include "base/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "base/errors.h"

namespace formation {

namespace fs = std::filesystem;

void EnsureParentDirectory(const std::string& path, const std::string& what) {
  const fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code error;
  fs::create_directories(parent, error);
  if (error || !fs::is_directory(parent)) {
    throw InputError(what + " '" + path + "': cannot create the folder '" + parent.string() + "'" +
                     (error ? ": " + error.message() : ""));
  }
}

std::string FirstMissingFolder(const std::string& path) {
  std::error_code error;
  fs::path missing;
  for (fs::path folder = fs::path(path).parent_path();
       !folder.empty() && !fs::exists(folder, error); folder = folder.parent_path()) {
    missing = folder;
    if (folder == folder.parent_path()) break;
  }
  return missing.string();
}

void RemoveCreatedFolders(const std::string& path, const std::string& first_missing) {
  if (first_missing.empty()) return;
  std::error_code error;
  for (fs::path folder = fs::path(path).parent_path(); !folder.empty();
       folder = folder.parent_path()) {
    if (!fs::remove(folder, error) || folder == fs::path(first_missing)) return;
  }
}

std::string TemporaryPathFor(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() /
          ("." + target.filename().string() + ".partial-" + std::to_string(::getpid())))
      .string();
}

void CommitTemporaryFile(const std::string& temporary, const std::string& path,
                         const std::string& what) {
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    const std::string reason = error.message();  // before remove() overwrites `error`
    fs::remove(temporary, error);
    throw InputError(what + " '" + path + "': cannot write it: " + reason);
  }
}

std::string WriteTemporaryFile(const std::string& path, const std::string& content,
                               const std::string& what) {
  EnsureParentDirectory(path, what);
  const std::string temporary = TemporaryPathFor(path);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << content;
  out.flush();
  if (!out) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError(what + " '" + path + "': cannot write it");
  }
  return temporary;
}

void WriteFileAtomically(const std::string& path, const std::string& content,
                         const std::string& what) {
  CommitTemporaryFile(WriteTemporaryFile(path, content, what), path, what);
}

}  // namespace formation
