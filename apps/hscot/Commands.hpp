#pragma once
// The subcommands of the hscot CLI. Each add* function registers a subcommand whose callback parses into an options
// struct and calls the library; errors propagate as exceptions and main() turns them into one line and exit 2.

#include <CLI/CLI.hpp>

namespace hscot::cli {

void addEnvCommands(CLI::App& app);
void addSolveCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addFeedbackCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addAnalyzeCommand(CLI::App& app);
void addSlurmCommand(CLI::App& app);
void addQueriesCommand(CLI::App& app);
/// `queries serve`, added to the `queries` subcommand (call after addQueriesCommand).
void addQueriesServeCommand(CLI::App& app);
void addAnswersCommand(CLI::App& app);

}  // namespace hscot::cli
