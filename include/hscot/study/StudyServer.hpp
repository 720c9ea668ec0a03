#pragma once
// `hscot queries serve DIR` (docs/queries.md "The study server"): DIR's answering page for any number of respondents
// at once, every answer stored in DIR/answers.sqlite (study/StudyDatabase.hpp) before it is acknowledged.
//
//   GET  /                      a new respondent: 302 to /?respondent=<fresh id>
//   GET  /?respondent=ID        the page, with the study descriptor for ID (study/StudyRequests.hpp)
//   GET  /pictures/<name>       DIR/pictures/<name> (.png or .svg; a plain name, nothing else of DIR)
//   POST /api/answers           one answer (study/StudyRequests.hpp): 200 {"stored": true|false (a repeat)}, or 4xx
//                               {"error": reason}; 500 when the database cannot write (the client retries)
//   GET  /api/progress          per respondent: queries answered of the total, the last answer's time (JSON)
//   GET  /progress              the same as a page
// Anything else is 404 (405 for a known path with another method); bodies over kStudyBodyLimit are 413.
//
// The server listens on loopback unless allowRemote: another address without it is an error before anything
// starts. Every stored answer and every refused request is one line to `log`.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace hscot {

struct StudyServerOptions {
  std::filesystem::path folder;
  std::string bind = "127.0.0.1";
  int port = 8000;  ///< 0: any free port
  bool allowRemote = false;
  unsigned threads = 16;  ///< connections served at once
};

/// A numeric address of 127.0.0.0/8 or ::1, or "localhost" (served on 127.0.0.1, not looked up): the addresses a
/// server may bind without --allow-remote. A host name is never loopback here, whatever it resolves to.
[[nodiscard]] bool isLoopbackAddress(const std::string& address);
/// The address actually bound: "localhost" is 127.0.0.1, any other address as given.
[[nodiscard]] std::string listenAddress(const std::string& bind);

class StudyServer {
 public:
  using Log = std::function<void(const std::string&)>;
  /// Checks the address, reads DIR/queries.json, opens (or creates) DIR/answers.sqlite and binds the port; throws
  /// std::invalid_argument with one line on any failure.
  StudyServer(const StudyServerOptions& options, Log log);
  ~StudyServer();
  StudyServer(const StudyServer&) = delete;
  StudyServer& operator=(const StudyServer&) = delete;

  [[nodiscard]] int port() const;
  [[nodiscard]] std::string url() const;  ///< http://ADDRESS:PORT/
  [[nodiscard]] std::string summary() const;  ///< export id, questions, the database file
  /// Serves until stop() (from another thread).
  void run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hscot
