#pragma once
// Each sub-command lives in its own cli/cmd_*.cpp and registers itself here, so main stays small:
//   static void setup(CLI::App& app) { auto* sub = app.add_subcommand("x", "..."); ... }
//   PCMDM_REGISTER_COMMAND(setup, 40);   // 40 orders it in --help
// The callback runs the command and throws pcmdm::Error on bad input.
#include <CLI/CLI.hpp>

namespace pcmdm::cli {

using CommandSetup = void (*)(CLI::App&);
bool register_command(CommandSetup setup, int order);
void setup_all_commands(CLI::App& app);

}  // namespace pcmdm::cli

#define PCMDM_REGISTER_COMMAND(fn, order) \
  static const bool pcmdm_registered_##fn = ::pcmdm::cli::register_command(fn, order)
