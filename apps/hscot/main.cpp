// hscot: machine teaching of reward functions across many environments and feedback modalities.
// Exit status: 0 success, 2 bad input or failure (one line on stderr naming the problem), 130, 143 or 129 when
// interrupted by SIGINT, SIGTERM or SIGHUP (Interrupt.hpp).
#include "Commands.hpp"
#include "Interrupt.hpp"

#include "hscot/core/PrintableText.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv) {
  CLI::App app{"hscot: machine teaching of reward functions across many environments and feedback modalities.\n"
               "The main job is scripts/run.sh (a reduced paper sweep with `hscot run`); docs/cli.md has every command."};
  app.set_version_flag("--version", std::string("hscot ") + HSCOT_VERSION);
  app.require_subcommand(1);
  hscot::cli::addEnvCommands(app);
  hscot::cli::addSolveCommand(app);
  hscot::cli::addDemoCommand(app);
  hscot::cli::addFeedbackCommand(app);
  hscot::cli::addRunCommand(app);
  hscot::cli::addReportCommand(app);
  hscot::cli::addSlurmCommand(app);
  hscot::cli::addAnalyzeCommand(app);
  hscot::cli::addQueriesCommand(app);
  hscot::cli::addQueriesServeCommand(app);
  hscot::cli::addAnswersCommand(app);
  hscot::cli::handleInterrupts();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    fmt::print(stderr, "hscot: error: {} (see hscot --help)\n", hscot::printableText(error.what()));
    return 2;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "hscot: error: out of memory (the input asks for more than this machine has; docs/cli.md lists "
                       "the limits)\n");
    return 2;
  } catch (const std::exception& error) {
    fmt::print(stderr, "hscot: error: {}\n", hscot::printableText(error.what()));
    return 2;
  }
  return 0;
}
