// The subcommands of `formation`, each registered on the CLI11 app with its flags.
#ifndef FORMATION_SRC_CLI_COMMANDS_H_
#define FORMATION_SRC_CLI_COMMANDS_H_

#include <functional>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

namespace formation::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;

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

}  // namespace formation::cli

#endif  // FORMATION_SRC_CLI_COMMANDS_H_
