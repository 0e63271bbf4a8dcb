#pragma once
// `pcmdm serve`: the HTTP API (one-shot generation, streaming sessions with progress events) and
// the web viewer's static files, on one port. docs/SERVE.md describes every endpoint and limit.
#include <functional>
#include <memory>
#include <string>

#include "model/motion_model.h"
#include "serve/serve_limits.h"

namespace pcmdm {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;       // 0 = any free port (see MotionServer::port())
  std::string web_root;  // folder with index.html; "" = API only (GET / says how to get the viewer)
  ServeLimits limits;
  std::function<void(const std::string&)> log;  // one line per request; none = quiet
};

class MotionServer {
 public:
  MotionServer(MotionModel& model, ServeOptions options);
  ~MotionServer();  // stops

  // Binds the socket; throws BadInput naming host:port when that fails. Returns the port.
  int bind();
  void listen();         // serves until stop(); bind() first
  void start();          // bind() + listen() on a background thread (tests)
  void stop();           // from any thread; ends open event streams
  bool running() const;  // listen() is serving
  int port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Where the viewer's built files are: `flag` if given (must hold index.html, else BadInput), else
// the first of <exe>/web, <exe>/../web/dist, <exe>/../share/pcmdm/web that holds index.html,
// else "".
std::string find_web_root(const std::string& flag);

}  // namespace pcmdm
