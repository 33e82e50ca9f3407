// The outputs of a command, checked before it starts work: a flight or a render that cannot
// write its results is refused up front (exit 2, the flag named), not after the work, and the
// check itself creates nothing. The writers (atomic_file.h) then create the missing folders.
#ifndef FORMATION_SRC_BASE_OUTPUT_PATHS_H_
#define FORMATION_SRC_BASE_OUTPUT_PATHS_H_

#include <string>
#include <vector>

namespace formation {

// One output file and the flag (or field) that named it, for the messages.
struct OutputPath {
  std::string path;
  std::string flag;
};

// Throws InputError naming the flag and the path when an output file cannot be written: an empty
// name or one ending in '/', an existing folder or other non-regular file (a device, a socket)
// under that name, a parent that is a file, an existing folder on the way that is not writable,
// or two outputs naming the same file (compared after resolving symbolic links). Creates nothing.
void CheckOutputPaths(const std::vector<OutputPath>& outputs);

// The same for an output folder (plot's --out-dir): not an existing file, and the nearest
// existing folder on its path writable. Creates nothing.
void CheckOutputFolder(const std::string& path, const std::string& flag);

}  // namespace formation

#endif  // FORMATION_SRC_BASE_OUTPUT_PATHS_H_
