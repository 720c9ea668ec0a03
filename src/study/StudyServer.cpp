// The study server (include/hscot/study/StudyServer.hpp) over cpp-httplib.

#include "hscot/study/StudyServer.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Interruption.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryPage.hpp"
#include "hscot/study/StudyDatabase.hpp"
#include "hscot/study/StudyRequests.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <fmt/format.h>

#include <mutex>
#include <shared_mutex>

namespace hscot {
namespace study_server_detail {

constexpr const char* kJson = "application/json";

void reply(httplib::Response& res, int status, const nlohmann::ordered_json& body) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), kJson);
}

void refuse(httplib::Response& res, int status, const std::string& reason) {
  reply(res, status, {{"error", reason}});
}

/// The reason a refused request is logged with: the {"error"} of our own replies, else the status's phrase.
std::string refusalReason(const httplib::Response& res) {
  if (res.get_header_value("Content-Type") == kJson) {
    const nlohmann::json body = nlohmann::json::parse(res.body, nullptr, false);
    if (body.is_object() && body.contains("error") && body["error"].is_string()) return body["error"];
  }
  switch (res.status) {
    case 404: return "no such page";
    case 405: return "method not allowed";
    case 413: return fmt::format("the body is over {} bytes", kStudyBodyLimit);
    default: return "HTTP status " + std::to_string(res.status);
  }
}

}  // namespace study_server_detail

bool isLoopbackAddress(const std::string& address) {
  // Numeric addresses only (a host name such as "127.example.com" may resolve anywhere); "localhost" is served on
  // 127.0.0.1 itself (listenAddress), never through the resolver.
  if (address == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, address.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, address.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

std::string listenAddress(const std::string& bind) { return bind == "localhost" ? "127.0.0.1" : bind; }

struct StudyServer::Impl {
  StudyServerOptions options;
  Log log;
  std::mutex logMutex;
  QuerySet set;
  nlohmann::ordered_json queriesJson;
  std::unique_ptr<StudyDatabase> database;
  httplib::Server server;
  int port = 0;

  void say(const std::string& line) {
    const std::lock_guard<std::mutex> lock(logMutex);
    if (log) log(line);
  }

  void routes();
  void postAnswer(const httplib::Request& req, httplib::Response& res);
};

void StudyServer::Impl::routes() {
  using namespace study_server_detail;
  const auto page = [this](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("respondent")) {
      res.set_redirect("/?respondent=" + newRespondentId());
      res.set_header("Cache-Control", "no-store");
      return;
    }
    const std::string respondent = req.get_param_value("respondent");
    if (!isStudyId(respondent))
      return refuse(res, 400, fmt::format("a respondent id is 1 to {} letters, digits, '-' or '_'", kStudyIdLength));
    res.set_header("Cache-Control", "no-store");
    res.set_content(queryPageHtml(queriesJson, studyDescriptor(respondent, set.exportId,
                                                                database->answeredQueries(respondent))), "text/html; charset=utf-8");
  };
  server.Get("/", page);
  server.Get("/index.html", page);
  server.Get(R"(/pictures/([A-Za-z0-9_-]{1,64})\.(png|svg))", [this](const httplib::Request& req,
                                                                      httplib::Response& res) {
    const std::filesystem::path file = options.folder / "pictures" / (req.matches[1].str() + "." + req.matches[2].str());
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) return refuse(res, 404, "no such picture");
    std::string bytes;
    try {
      bytes = readTextFile(file);
    } catch (const std::exception&) {
      return refuse(res, 404, "no such picture");
    }
    res.set_content(bytes, req.matches[2].str() == "png" ? "image/png" : "image/svg+xml");
  });
  server.Post("/api/answers", [this](const httplib::Request& req, httplib::Response& res) { postAnswer(req, res); });
  server.Get("/api/progress", [this](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, studyProgressJson(database->progress(), set));
  });
  server.Get("/progress", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(studyProgressHtml(database->progress(), set), "text/html; charset=utf-8");
  });
  // A known path asked with another method.
  const auto notAllowed = [](const httplib::Request&, httplib::Response& res) {
    refuse(res, 405, "method not allowed");
  };
  server.Get("/api/answers", notAllowed);
  for (const char* path : {"/", "/index.html", "/api/progress", "/progress"}) {
    server.Post(path, notAllowed);
  }
  server.Put(".*", notAllowed);
  server.Delete(".*", notAllowed);
  server.Patch(".*", notAllowed);
  server.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    if (res.status >= 400)
      say(fmt::format("refused {} {} from {}: {} {}", printableText(req.method), printableText(req.path).substr(0, 120),
                      req.remote_addr, res.status, printableText(refusalReason(res))));
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    refuse(res, 500, "the server failed on this request");
  });
}

void StudyServer::Impl::postAnswer(const httplib::Request& req, httplib::Response& res) {
  using namespace study_server_detail;
  StudySubmission submission;
  try {
    submission = parseStudySubmission(req.body, set);
  } catch (const StudyRefusal& refusal) {
    return refuse(res, refusal.status(), refusal.what());
  }
  StoreResult stored;
  try {
    // Held shared: an interrupted server exits between two answers, never inside a commit.
    const std::shared_lock<std::shared_mutex> writing(outputWriteLock());
    stored = database->store(submission);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool conflict = what.rfind("submission ", 0) == 0;
    return refuse(res, conflict ? 409 : 500, what);
  }
  const bool fresh = stored.outcome == StoreOutcome::Stored;
  reply(res, 200, {{"stored", fresh}, {"answered", stored.answered}, {"of", set.queries.size()}});
  say(fmt::format("{} respondent {} query {} (submission {}; {} of {} answered)", fresh ? "stored" : "repeated",
                  submission.respondent, submission.queryId, submission.submission, stored.answered,
                  set.queries.size()));
  if (fresh && stored.firstAnswerToQuery && stored.answered == set.queries.size()) {
    const std::vector<RespondentProgress> progress = database->progress();
    std::size_t finished = 0;
    for (const RespondentProgress& p : progress)
      if (p.answered >= set.queries.size()) ++finished;
    say(fmt::format("respondent {} finished: {} of {} questions answered; {} of {} respondents finished",
                    submission.respondent, stored.answered, set.queries.size(), finished, progress.size()));
  }
}

StudyServer::StudyServer(const StudyServerOptions& options, Log log) : impl_(std::make_unique<Impl>()) {
  if (!options.allowRemote && !isLoopbackAddress(options.bind))
    throwInvalid("queries serve: --bind {} is not a loopback address; to let other machines answer, add "
                 "--allow-remote (anyone who can reach the port can then submit answers)",
                 options.bind);
  if (options.port < 0 || options.port > 65535) throwInvalid("queries serve: --port {} is not 0..65535", options.port);
  Impl& s = *impl_;
  s.options = options;
  s.log = std::move(log);
  const std::filesystem::path queriesFile = options.folder / "queries.json";
  s.set = readQuerySet(queriesFile);
  if (s.set.queries.empty())
    throwInvalid("queries serve: {} has no questions (a question pool: pick some with `hscot queries next`)",
                 queriesFile.string());
  s.queriesJson = nlohmann::ordered_json::parse(readTextFile(queriesFile));
  s.database = std::make_unique<StudyDatabase>(options.folder / kStudyDatabaseFile, s.set.exportId,
                                               StudyDatabase::Mode::OpenOrCreate);
  const unsigned threads = std::max(2u, options.threads);
  s.server.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.server.set_payload_max_length(kStudyBodyLimit);
  s.server.set_tcp_nodelay(true);  // a reply is two writes (head, body): no 40 ms Nagle wait on a kept-alive connection
  s.server.set_keep_alive_max_count(100);
  s.server.set_keep_alive_timeout(2);
  s.server.set_read_timeout(10);
  s.server.set_write_timeout(10);
  s.routes();
  const std::string address = listenAddress(options.bind);
  s.port = options.port == 0 ? s.server.bind_to_any_port(address) : options.port;
  if (options.port != 0 && !s.server.bind_to_port(address, options.port)) s.port = -1;
  if (s.port <= 0)
    throwInvalid("queries serve: cannot listen on {} port {} (in use, or not an address of this machine)",
                 options.bind, options.port);
}

StudyServer::~StudyServer() = default;

int StudyServer::port() const { return impl_->port; }

std::string StudyServer::url() const {
  const std::string& host = impl_->options.bind;
  return host.find(':') != std::string::npos ? fmt::format("http://[{}]:{}/", host, impl_->port)
                                             : fmt::format("http://{}:{}/", host, impl_->port);
}

std::string StudyServer::summary() const {
  return fmt::format("export {}, {} questions; answers in {} ({} stored so far)", impl_->set.exportId,
                     impl_->set.queries.size(), impl_->database->file().string(), impl_->database->rowCount());
}

void StudyServer::run() {
  if (!impl_->server.listen_after_bind())
    throwInvalid("queries serve: the server on {} stopped with an error", url());
}

void StudyServer::stop() { impl_->server.stop(); }

}  // namespace hscot
