#pragma once
// A real `pcmdm serve` on loopback (any free port), in-process, over the tiny model saved to and
// loaded from disk, and an HTTP client for it.
#include <httplib.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "model/motion_model.h"
#include "serve/motion_server.h"

namespace pcmdm::testing {

// The tiny model, saved once per test binary and loaded back (MotionModel::load).
MotionModel& loaded_tiny_model();
std::string tiny_model_dir();

ServeLimits test_limits();  // 5 default steps, small caps

struct Reply {
  int status = 0;  // 0: no reply
  std::string text;
  nlohmann::json json;  // parsed when the reply is JSON, else null
  std::string header(const std::string& name) const;
  httplib::Headers headers;
};

class LiveServer {
 public:
  explicit LiveServer(ServeLimits limits = test_limits(), std::string web_root = "");
  ~LiveServer();
  int port() const { return server_->port(); }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port()); }
  Reply get(const std::string& path);
  Reply post(const std::string& path, const std::string& body);
  Reply post(const std::string& path, const nlohmann::json& body) { return post(path, body.dump()); }
  Reply del(const std::string& path);
  std::string new_session(const nlohmann::json& settings = nlohmann::json::object());

 private:
  std::unique_ptr<MotionServer> server_;
};

}  // namespace pcmdm::testing
