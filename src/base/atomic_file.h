// Output files appear whole or not at all: write a temporary file beside the target, then
// rename it over the target (rename is atomic within one folder).
#ifndef FORMATION_SRC_BASE_ATOMIC_FILE_H_
#define FORMATION_SRC_BASE_ATOMIC_FILE_H_

#include <string>

namespace formation {

// Creates the folder that will hold `path` if it is missing. Throws InputError naming `what`
// (the flag) and the path when it cannot be created or is not a folder.
void EnsureParentDirectory(const std::string& path, const std::string& what);

// The outermost folder on the way to `path` that does not exist yet (what EnsureParentDirectory
// would create first), or "" when the parent exists.
std::string FirstMissingFolder(const std::string& path);

// Undoes EnsureParentDirectory after a failure: removes the folders from the parent of `path` up
// to `first_missing` (from FirstMissingFolder before creating them), each only if it is empty.
void RemoveCreatedFolders(const std::string& path, const std::string& first_missing);

// A temporary name in the same folder as `path`, unique to this process.
std::string TemporaryPathFor(const std::string& path);

// EnsureParentDirectory, then writes `content` whole to TemporaryPathFor(path) and returns that
// name, for CommitTemporaryFile. Throws InputError naming `what` and the path on failure; no
// partial file remains.
std::string WriteTemporaryFile(const std::string& path, const std::string& content,
                               const std::string& what);

// EnsureParentDirectory, then writes `content` to a temporary file and renames it to `path`.
// Throws InputError naming `what` and the path on failure; no partial file remains.
void WriteFileAtomically(const std::string& path, const std::string& content,
                         const std::string& what);

// Renames a finished temporary file onto `path`; removes it and throws on failure.
void CommitTemporaryFile(const std::string& temporary, const std::string& path,
                         const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_BASE_ATOMIC_FILE_H_
