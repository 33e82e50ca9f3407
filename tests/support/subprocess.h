// Running the command line from a test: a shell command's exit status and output, and
// build/formation run from the source folder (so models/... paths resolve as in the README).
#ifndef FORMATION_TESTS_SUPPORT_SUBPROCESS_H_
#define FORMATION_TESTS_SUPPORT_SUBPROCESS_H_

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

// MuJoCo's own loader, mujoco-testxml, on `model` (absolute, or relative to `work_dir`), run in
// `work_dir`, where it writes its copies. It exits 0 even on errors, so its output decides.
inline bool MujocoTestxmlAccepts(const std::string& work_dir, const std::string& model,
                                 std::string* output) {
  const Outcome outcome = Shell("cd '" + work_dir + "' && mujoco-testxml '" + model + "'");
  *output = outcome.output;
  return outcome.status == 0 && output->find("Error") == std::string::npos &&
         output->find("Comparison of original and saved model") != std::string::npos;
}

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_SUBPROCESS_H_
