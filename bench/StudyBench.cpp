// Study server benchmarks (docs/queries.md "The study server"): answers stored per second.
//   BM_StudyStore          StudyDatabase::store, one answer per transaction (WAL, synchronous = FULL): the fsync of
//                          each commit bounds it
//   BM_StudyStoreHttp/T    the same through POST /api/answers on loopback (StudyServer, validation included), from T
//                          client threads (one connection each, kept alive)
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/study/StudyDatabase.hpp"
#include "hscot/study/StudyServer.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>

namespace study_bench {

std::filesystem::path benchFolder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("hscot-bench-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::atomic<long> submissionCounter{0};

void BM_StudyStore(benchmark::State& state) {
  const std::filesystem::path folder = benchFolder("store");
  {
    hscot::StudyDatabase db(folder / "answers.sqlite", "0123456789abcdef", hscot::StudyDatabase::Mode::OpenOrCreate);
    long n = 0;
    for (auto _ : state) {
      ++n;
      db.store({fmt::format("s{}", n), fmt::format("r{}", n % 200), fmt::format("q{}", n % 10),
                R"({"id":"q1","choice":"A","seconds":2.5})", 2.5});
    }
    state.SetItemsProcessed(n);
  }
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_StudyStore)->Unit(benchmark::kMicrosecond)->UseRealTime();

/// A served export of the queries cell's HSCOT set (tests/data/queries/gridworld.toml).
const hscot::QueryExport& studyExport() {
  static const hscot::QueryExport exported = [] {
    hscot::CellConfig config = hscot::parseCellConfig(
        "[environment]\nfamily = \"gridworld\"\ncount = 8\nheldout_fraction = 0.25\nseed = 3\n[feedback]\n"
        "modalities = [\"demonstration\", \"comparison\", \"estop\", \"correction\"]\ntrajs_per_state = 6\n"
        "max_horizon = 30\ntotal_budget = 40\n[teaching]\nmethods = [\"hscot\"]\n",
        "bench");
    config.base.threads = 1;
    return hscot::exportQueries(hscot::runCell(config), "hscot", 0, {{"kind", "bench"}});
  }();
  return exported;
}

void BM_StudyStoreHttp(benchmark::State& state) {
  const hscot::QueryExport& exported = studyExport();
  const std::filesystem::path folder = benchFolder("http");
  hscot::writeQueryFolder(exported, folder / "study", {false});
  hscot::StudyServerOptions options;
  options.folder = folder / "study";
  options.port = 0;
  hscot::StudyServer server(options, nullptr);
  std::thread serving([&] { server.run(); });
  const int threads = static_cast<int>(state.range(0));
  long stored = 0;
  for (auto _ : state) {
    // Each iteration: every client thread posts 50 answers.
    std::vector<std::thread> clients;
    std::atomic<long> ok{0};
    for (int t = 0; t < threads; ++t)
      clients.emplace_back([&, t] {
        httplib::Client client("127.0.0.1", server.port());
        client.set_keep_alive(true);
        client.set_tcp_nodelay(true);
        for (int i = 0; i < 50; ++i) {
          const hscot::QueryAnswer& answer = exported.design.answers[static_cast<std::size_t>(i) %
                                                                      exported.design.answers.size()];
          const nlohmann::json body = {{"export_id", exported.queries.exportId},
                                       {"respondent", fmt::format("bench-{}", t)},
                                       {"submission", fmt::format("b{}", submissionCounter++)},
                                       {"answer", hscot::answerJson(answer)}};
          const auto reply = client.Post("/api/answers", body.dump(), "application/json");
          if (reply && reply->status == 200) ++ok;
        }
      });
    for (std::thread& c : clients) c.join();
    stored += ok;
    if (ok != threads * 50) state.SkipWithError("an answer was not stored");
  }
  state.SetItemsProcessed(stored);
  server.stop();
  serving.join();
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_StudyStoreHttp)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace study_bench
