// The subcommands of the hfvox tool. Each lives in its own file and registers itself with one
// line at namespace scope:
//
//   HFVOX_COMMAND(eval, "evaluate a model at points read from stdin", run_eval);
//
// where run_eval(const std::vector<std::string>& args) gets the arguments after the command
// name and returns the exit code.
#pragma once

#include <string>
#include <vector>

namespace hfvox::cli {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

std::vector<Command>& commands();

struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, CommandFn run) {
    commands().push_back({name, summary, run});
  }
};

}  // namespace hfvox::cli

#define HFVOX_COMMAND(name, summary, fn) \
  static const ::hfvox::cli::CommandRegistrar hfvox_command_##name(#name, summary, fn)
