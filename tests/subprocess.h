// Running the command line from a test: a shell command's exit status and output, and
// build/formation run from the source folder (so models/... paths resolve as in the README).
#ifndef FORMATION_TESTS_SUBPROCESS_H_
#define FORMATION_TESTS_SUBPROCESS_H_

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace formation::testing {

struct Outcome {
  int status;          // the exit status; -1 when the process did not exit normally
  std::string output;  // stdout, and stderr unless kept apart
};

inline Outcome Shell(const std::string& command, bool merge_stderr = true) {
  FILE* pipe = popen((command + (merge_stderr ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed: " + command};
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline Outcome Formation(const std::string& args, bool merge_stderr = true) {
  return Shell("cd " FORMATION_SOURCE_DIR " && " FORMATION_BINARY_DIR "/formation " + args,
               merge_stderr);
}

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUBPROCESS_H_
