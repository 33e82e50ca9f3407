// formation: the command line. Each subcommand maps flags onto the library and errors onto the
// exit statuses of cli/commands.h.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "base/errors.h"
#include "cli/commands.h"

int main(int argc, char** argv) {
  // A MuJoCo warning ends the run it happens in (flight/health_monitors.h); say it on stderr rather
  // than MuJoCo's default stdout and MUJOCO_LOG.TXT in the working directory.
  mju_user_warning = [](const char* message) {
    std::fprintf(stderr, "formation: MuJoCo warning: %s\n", message);
  };
  CLI::App app{"formation: delay-robust formation control of drones in MuJoCo"};
  app.require_subcommand(1);
  formation::cli::Commands commands = formation::cli::AddCommands(app);
  formation::cli::AddViewCommand(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    std::cerr << "formation: " << error.what() << " (see --help)\n";
    return formation::cli::kExitBadInput;
  }
  try {
    return commands.Run();
  } catch (const formation::InputError& error) {
    std::cerr << "formation: " << error.what() << "\n";
    return formation::cli::kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "formation: internal error: " << error.what() << "\n";
    return formation::cli::kExitInternal;
  }
}
