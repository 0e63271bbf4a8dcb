#include "serve_fixture.h"

#include <gtest/gtest.h>

#include "test_support.h"
#include "tiny_model.h"

namespace pcmdm::testing {
namespace {

Reply reply_of(const httplib::Result& r) {
  Reply out;
  if (!r) return out;
  out.status = r->status;
  out.text = r->body;
  out.headers = r->headers;
  out.json = nlohmann::json::parse(r->body, nullptr, false);
  if (out.json.is_discarded()) out.json = nullptr;
  return out;
}

std::unique_ptr<httplib::Client> client_for(int port) {
  auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
  // Generous: a test asserts what the server answers, never how fast. On a loaded 2-core machine
  // the 500-step generations of the limit tests took over 30 s, and a client that gave up first
  // read as a failed request (status 0).
  c->set_read_timeout(180, 0);
  return c;
}

}  // namespace

std::string tiny_model_dir() {
  static const std::string dir = save_tiny_model(make_temp_dir("serve-model") + "/tiny");
  return dir;
}

MotionModel& loaded_tiny_model() {
  static MotionModel model = MotionModel::load(tiny_model_dir(), torch::kCPU);
  return model;
}

ServeLimits test_limits() {
  ServeLimits l;
  l.default_steps = 5;
  l.max_segments_per_session = 3;
  l.max_sessions = 8;
  l.max_queued_jobs = 2;
  return l;
}

std::string Reply::header(const std::string& name) const {
  auto it = headers.find(name);
  return it == headers.end() ? "" : it->second;
}

LiveServer::LiveServer(ServeLimits limits, std::string web_root) {
  ServeOptions o;
  o.host = "127.0.0.1";
  o.port = 0;
  o.limits = limits;
  o.web_root = std::move(web_root);
  server_ = std::make_unique<MotionServer>(loaded_tiny_model(), o);
  server_->start();
}

LiveServer::~LiveServer() { server_->stop(); }

Reply LiveServer::get(const std::string& path) { return reply_of(client_for(port())->Get(path.c_str())); }

Reply LiveServer::post(const std::string& path, const std::string& body) {
  return reply_of(client_for(port())->Post(path.c_str(), body, "application/json"));
}

Reply LiveServer::del(const std::string& path) { return reply_of(client_for(port())->Delete(path.c_str())); }

std::string LiveServer::new_session(const nlohmann::json& settings) {
  Reply r = post("/api/sessions", settings);
  EXPECT_EQ(r.status, 201) << r.text;
  return r.json.is_object() ? r.json.value("id", "") : "";
}

}  // namespace pcmdm::testing
