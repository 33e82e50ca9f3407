#include "cli/commands.h"

namespace formation::cli {

int Commands::Run() const {
  for (const Entry& entry : entries_) {
    if (entry.app->parsed()) return entry.run();
  }
  return kExitBadInput;
}

Commands AddCommands(CLI::App& app) {
  Commands commands;
  AddRunCommand(app, commands);
  AddGenerateCommand(app, commands);
  AddRenderCommand(app, commands);
  AddPlotCommand(app, commands);
  AddAnalyzeCommand(app, commands);
  AddDesignCommand(app, commands);
  AddSweepCommand(app, commands);
  return commands;
}

}  // namespace formation::cli
