// hscot queries serve DIR: the study server (study/StudyServer.hpp; docs/queries.md "The study server"). It prints
// one line with its URL on stdout, one line per stored answer and refused request on stderr, and runs until SIGINT or
// SIGTERM (Interrupt.hpp: it exits between two answers, never inside a commit).
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/study/StudyServer.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace hscot::cli {

void addQueriesServeCommand(CLI::App& app) {
  CLI::App* queries = app.get_subcommand("queries");
  auto o = std::make_shared<StudyServerOptions>();
  CLI::App* serve = queries->add_subcommand(
      "serve", "serve an export's answering page to many respondents, storing every answer in DIR/answers.sqlite");
  serve->add_option("DIR", o->folder, "an export folder (queries export, or a batch of queries next)")
      ->required()
      ->check(kNonEmptyPath);
  serve->add_option("--port", o->port, "the TCP port; 0 picks a free one")->check(integerIn(0, 65535));
  serve->add_option("--bind", o->bind, "the address to listen on (another than loopback needs --allow-remote)");
  serve->add_flag("--allow-remote", o->allowRemote,
                  "allow a --bind address other machines can reach (a study on a local network)");
  serve->add_option("--threads", o->threads, "connections served at once")->check(integerIn(2, 256));
  serve->callback([o] {
    StudyServer server(*o, [](const std::string& line) {
      fmt::print(stderr, "hscot: {}\n", line);
      std::fflush(stderr);
    });
    fmt::print("hscot: serving {} at {} ({})\n", o->folder.string(), server.url(), server.summary());
    std::fflush(stdout);
    server.run();
  });
}

}  // namespace hscot::cli
