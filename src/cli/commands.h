// The subcommands of `formation`, each registered on the CLI11 app with its flags.
#ifndef FORMATION_SRC_CLI_COMMANDS_H_
#define FORMATION_SRC_CLI_COMMANDS_H_

#include <functional>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

namespace formation::cli {

// Every exit status of `formation` (README.md and models/README.md quote them).
inline constexpr int kExitOk = 0;
// A bug: an unexpected exception, a FORMATION_DEMAND that failed (demand.h).
inline constexpr int kExitInternal = 1;
// Bad input (InputError): the message names the file, field or flag.
inline constexpr int kExitBadInput = 2;
// The run diverged or went non-finite; its telemetry and summary are still written.
inline constexpr int kExitDiverged = 3;
// `design`: no certified design (constraints infeasible, Ipopt failed, not certified).
inline constexpr int kExitNoDesign = 4;
// `run`, `render` with --on-collision stop: two drones (or a drone and an obstacle) collided and
// the flight ended there; its telemetry and summary are still written.
inline constexpr int kExitCollision = 4;

// Holds every subcommand's parsed flags; Run() executes the one the user chose.
class Commands {
 public:
  struct Entry {
    CLI::App* app;
    std::function<int()> run;
  };
  void Add(CLI::App* app, std::function<int()> run) { entries_.push_back({app, std::move(run)}); }
  int Run() const;

 private:
  std::vector<Entry> entries_;
};

Commands AddCommands(CLI::App& app);

// One registration function per subcommand (one file each).
void AddRunCommand(CLI::App& app, Commands& commands);
void AddGenerateCommand(CLI::App& app, Commands& commands);
void AddRenderCommand(CLI::App& app, Commands& commands);
void AddPlotCommand(CLI::App& app, Commands& commands);
void AddAnalyzeCommand(CLI::App& app, Commands& commands);
void AddDesignCommand(CLI::App& app, Commands& commands);
void AddSweepCommand(CLI::App& app, Commands& commands);
// `view` opens a window (GLFW): registered by main.cc, not AddCommands, so that the Python module,
// which parses the other commands' flags, does not link the windowing libraries.
void AddViewCommand(CLI::App& app, Commands& commands);

}  // namespace formation::cli

#endif  // FORMATION_SRC_CLI_COMMANDS_H_
