#include "serve/motion_server.h"

// Built against the Debian library: CMake passes its CPPHTTPLIB_* definitions (cpp-httplib.pc).
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "export/motion_files.h"
#include "model/model_card.h"
#include "sampling/prompt_words.h"
#include "sampling/sampler_registry.h"
#include "serve/api_requests.h"
#include "serve/http_error.h"
#include "serve/http_front_door.h"
#include "serve/job_gate.h"
#include "serve/motion_document.h"
#include "serve/stream_session.h"
#include "text/builtin_text_encoder.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr auto kHeartbeat = std::chrono::seconds(15);

uint64_t random_seed() {
  static std::mutex mutex;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard<std::mutex> lock(mutex);
  return rng() >> 11;  // 53 bits: exact as a JavaScript number
}

void send_json(httplib::Response& res, int status, const json& j) {
  res.status = status;
  res.set_content(dump_json(j), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

void send_attachment(httplib::Response& res, const std::string& bytes, const std::string& filename,
                     const std::string& content_type) {
  res.status = 200;
  res.set_header("Content-Disposition", "attachment; filename=\"" + filename + "\"");
  res.set_content(bytes, content_type);
}

// cpp-httplib parses, routes and answers each request; the connections themselves belong to
// HttpFrontDoor, which hands a worker only requests that arrived in full.
class HttpCore : public httplib::Server {
 public:
  ~HttpCore() override { close_listener(); }
  bool answer(httplib::Stream& stream, bool close_connection, bool& connection_closed) {
    return process_request(stream, close_connection, connection_closed, nullptr);
  }
  int listener() const { return svr_sock_; }
  // Also ends the answers streamed in chunks (event streams), which stop once this is invalid.
  void close_listener() {
    const socket_t sock = svr_sock_.exchange(INVALID_SOCKET);
    if (sock == INVALID_SOCKET) return;
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
  }
};

FrontDoorOptions front_door_options(const ServeLimits& l) {
  FrontDoorOptions o;
  o.framing.max_body_bytes = l.max_body_bytes;
  // Event streams and generations waiting for their turn hold a worker each; 8 more answer the rest.
  o.workers = l.http_workers > 0 ? l.http_workers : 8 + l.max_event_streams + l.max_queued_jobs + l.max_running_jobs;
  o.max_waiting = l.max_waiting_requests;
  o.max_connections = l.max_connections;
  o.request_seconds = l.request_timeout_seconds;
  o.idle_seconds = l.idle_connection_seconds;
  o.retry_after_seconds = l.retry_after_seconds;
  return o;
}

const char* kNoViewerPage =
    "<!doctype html><meta charset=utf-8><title>pcmdm serve</title>"
    "<p>The viewer's files were not found next to the binary. Build them with <code>web/build.sh</code> "
    "or pass <code>--web-root DIR</code> (a folder holding index.html). The API is up: see "
    "<code>docs/SERVE.md</code>, e.g. <a href=\"/api/model\">/api/model</a>.</p>\n";

}  // namespace

struct MotionServer::Impl {
  MotionModel& model;
  ServeOptions options;
  HttpCore http;
  HttpFrontDoor front;
  SessionStore sessions;
  JobGate gate;
  std::atomic<int> event_streams{0};
  std::thread thread;
  int port = -1;

  Impl(MotionModel& m, ServeOptions o)
      : model(m),
        options(std::move(o)),
        front(front_door_options(options.limits),
              [this](httplib::Stream& s, bool close, bool& closed) { return http.answer(s, close, closed); }),
        sessions(options.limits),
        gate(options.limits.max_running_jobs, options.limits.max_queued_jobs) {}

  // Every handler runs through here: bad input is 400, refusals carry their status, and nothing
  // escapes as a crash.
  void guarded(httplib::Response& res, const std::function<void()>& handler) {
    try {
      handler();
    } catch (const HttpError& e) {
      send_error(res, e.status(), e.what());
      if (e.status() == 503) res.set_header("Retry-After", std::to_string(options.limits.retry_after_seconds));
    } catch (const Error& e) {
      send_error(res, e.kind() == ErrorKind::BadInput ? 400 : 500, e.what());
    } catch (const std::exception& e) {
      send_error(res, 500, std::string("internal error: ") + e.what());
    }
  }

  std::unique_ptr<JobGate::Ticket> admit() {
    auto ticket = gate.try_admit();
    if (!ticket)
      throw HttpError(503, "the server is busy: " + std::to_string(gate.running()) + " generation(s) running and " +
                               std::to_string(gate.waiting()) + " waiting; try again shortly");
    return ticket;
  }

  // The admitted job's turn, or 503 when it does not come within --queue-wait: a slow queue says
  // so instead of keeping the client waiting beyond its patience.
  void wait_turn(JobGate::Ticket& ticket) {
    const auto limit = std::chrono::milliseconds(int64_t(options.limits.max_queue_wait_seconds * 1000));
    if (!ticket.wait_turn_for(limit)) {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", options.limits.max_queue_wait_seconds);
      throw HttpError(503, std::string("the server is busy: no turn for this generation within ") + seconds +
                               " s; try again shortly");
    }
  }

  json model_info() const {
    json j;
    j["fps"] = model.fps;
    j["min_seconds"] = model.min_frames / model.fps;
    j["max_seconds"] = model.max_frames / model.fps;
    j["min_frames"] = model.min_frames;
    j["max_frames"] = model.max_frames;
    j["past_frames"] = model.config.past_frames;
    j["architecture"] = model.config.past_frames > 0 ? "pcmdm" : "mdm";
    j["n_joints"] = model.skeleton.n_joints();
    j["joint_names"] = model.skeleton.names;
    j["parents"] = model.skeleton.parents;
    if (auto* builtin = dynamic_cast<const BuiltinTextEncoderImpl*>(model.text_module.get()))
      j["vocabulary"] = builtin->tokenizer().words();
    j["provenance"] = model.provenance;
    j["card"] = model_card(model);  // the viewer's "Words the model knows"
    j["samplers"] = names_of(sampler_catalogue());
    j["session_samplers"] = names_of(sampler_catalogue(), true);
    const ServeLimits& l = options.limits;
    j["limits"] = {{"max_body_bytes", l.max_body_bytes},
                   {"max_prompt_chars", l.max_prompt_chars},
                   {"max_prompts_per_request", l.max_prompts_per_request},
                   {"max_segments_per_session", l.max_segments_per_session},
                   {"max_prompt_seconds", l.max_prompt_seconds},
                   {"max_sessions", l.max_sessions},
                   {"session_idle_seconds", l.session_idle_seconds},
                   {"max_running_jobs", l.max_running_jobs},
                   {"max_queued_jobs", l.max_queued_jobs},
                   {"max_event_streams", l.max_event_streams},
                   {"min_steps", l.min_steps},
                   {"max_steps", l.max_steps},
                   {"default_steps", l.default_steps}};
    return j;
  }

  // POST /api/generate: the whole stream at once, with any of the four samplers.
  void generate(const httplib::Request& req, httplib::Response& res) {
    GenerateRequest r = parse_generate_request(req.body, options.limits, random_seed(), sampler_catalogue());
    const std::vector<SegmentPlan> plan = stream_plan(model, r.prompts);  // long prompts: several windows
    read_prompt_words(model, r.prompts, r.options.strict_words);          // unreadable words: 400 before queueing
    check_plan(r.options.sampler, plan, r.options.sampler_options, model.config.max_frames);
    auto ticket = admit();
    wait_turn(*ticket);
    const auto t0 = Clock::now();
    GeneratedMotion g = generate_stream(model, r.prompts, r.options);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.format != "json") {  // one of the export formats (export/motion_files.h)
      const MotionFormat& f = motion_format(r.format, "field \"format\"");
      return send_attachment(res, f.format(g), f.file, f.content_type);
    }
    json j = motion_json(g);
    j.update(settings_json(r.options));
    j["generation_seconds"] = seconds;
    send_json(res, 200, j);
  }

  void create_session(const httplib::Request& req, httplib::Response& res) {
    SessionSettings settings = parse_session_request(req.body, options.limits, random_seed(), sampler_catalogue());
    auto session = sessions.create(settings, model);
    send_json(res, 201, session->document());
  }

  // POST /api/sessions/{id}/prompts: one more segment, conditioned on the motion so far.
  void append_prompt(const std::string& id, const httplib::Request& req, httplib::Response& res) {
    auto session = sessions.get(id);
    Prompt prompt = parse_prompt_request(req.body, options.limits);
    const StreamReading words = read_prompt_words(model, {prompt}, false);  // everyday words, as generate
    prompt.text = words.texts[0];
    if (!session->try_begin())
      throw HttpError(409, "session " + id + " is still generating its previous segment; wait for it");
    struct EndOnExit {
      StreamSession& s;
      ~EndOnExit() { s.end(); }
    } end_on_exit{*session};
    session->check_append(model, prompt, options.limits);
    const int index = session->n_segments();
    auto ticket = admit();
    EventLog& events = session->events();
    const int ahead = gate.running() + gate.waiting() - 1;  // jobs before this one
    events.publish("queued", dump_json({{"segment", index}, {"jobs_ahead", ahead}}));
    try {
      wait_turn(*ticket);
    } catch (const HttpError& e) {
      events.publish("error", dump_json({{"segment", index}, {"error", e.what()}}));
      throw;
    }
    const auto t0 = Clock::now();
    int first_changed = 0;
    try {
      int last_percent = -1;
      first_changed = session->append(model, prompt, [&](int done, int total) {
        const int percent = done * 100 / total;
        if (percent == last_percent) return;
        last_percent = percent;
        events.publish("progress", dump_json({{"segment", index}, {"step", done}, {"total", total}}));
      });
    } catch (const std::exception& e) {
      events.publish("error", dump_json({{"segment", index}, {"error", e.what()}}));
      throw;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    events.publish(
        "segment",
        dump_json({{"segment", index}, {"n_frames", session->n_frames()}, {"first_changed_frame", first_changed}}));
    json j = session->document(first_changed);
    j["appended"] = index;
    if (!words.notices.empty()) j["notices"] = words.notices;
    j["generation_seconds"] = seconds;
    send_json(res, 200, j);
  }

  // GET /api/sessions/{id}/events: server-sent events until the session ends or the client leaves.
  void event_stream(const std::string& id, const httplib::Request& req, httplib::Response& res) {
    auto session = sessions.get(id);
    if (++event_streams > options.limits.max_event_streams) {
      --event_streams;
      throw HttpError(503, "too many open event streams (" + std::to_string(options.limits.max_event_streams) + ")");
    }
    uint64_t last = session->events().last_seq();
    if (req.has_header("Last-Event-ID")) {
      try {
        last = std::min<uint64_t>(std::stoull(req.get_header_value("Last-Event-ID")), last);
      } catch (const std::exception&) {  // a malformed id: start from now
      }
    }
    auto cursor = std::make_shared<uint64_t>(last);
    auto opened = std::make_shared<bool>(false);
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [session, cursor, opened](size_t, httplib::DataSink& sink) {
          if (!*opened) {
            *opened = true;
            const std::string hello = ": connected\n\n";
            return sink.write(hello.data(), hello.size());
          }
          Event e = session->events().next(*cursor, kHeartbeat);
          if (session->events().closed()) {
            sink.done();
            return true;
          }
          const std::string text = e.seq == 0 ? std::string(": keep-alive\n\n") : format_sse(e);
          if (e.seq != 0) *cursor = e.seq;
          return sink.write(text.data(), text.size());
        },
        [this](bool) { --event_streams; });
  }

  void routes() {
    const std::string session = R"(/api/sessions/([0-9a-f]{1,64}))";
    http.Get("/api/health", [this](const httplib::Request&, httplib::Response& res) {
      const FrontDoorStats f = front.stats();
      send_json(res, 200,
                {{"status", "ok"},
                 {"running", gate.running()},
                 {"waiting", gate.waiting()},
                 {"sessions", sessions.size()},
                 {"http",
                  {{"connections", f.connections},
                   {"workers", f.workers},
                   {"busy", f.busy},
                   {"waiting", f.waiting},
                   {"answered", f.answered},
                   {"refused_busy", f.refused_busy},
                   {"refused_malformed", f.refused_malformed},
                   {"timed_out", f.timed_out}}}});
    });
    http.Get("/api/model", [this](const httplib::Request&, httplib::Response& res) {
      guarded(res, [&] { send_json(res, 200, model_info()); });
    });
    http.Post("/api/generate", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { generate(req, res); });
    });
    http.Post("/api/sessions", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { create_session(req, res); });
    });
    http.Get(session, [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] {
        int from = 0;
        if (req.has_param("from_frame")) {
          const std::string v = req.get_param_value("from_frame");
          check_input(!v.empty() && v.size() < 10 && v.find_first_not_of("0123456789") == std::string::npos,
                      "from_frame", "must be a non-negative integer");
          from = std::stoi(v);
        }
        send_json(res, 200, sessions.get(req.matches[1])->document(from));
      });
    });
    http.Delete(session, [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] {
        if (!sessions.remove(req.matches[1]))
          throw HttpError(404, "unknown or expired session '" + std::string(req.matches[1]) + "'");
        res.status = 204;
      });
    });
    http.Post(session + "/prompts", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { append_prompt(req.matches[1], req, res); });
    });
    // GET /api/sessions/{id}/bvh, /glb, ...: the motion so far in one of the export formats.
    for (const MotionFormat& f : motion_formats()) {
      http.Get(session + "/" + f.name, [this, &f](const httplib::Request& req, httplib::Response& res) {
        guarded(res, [&] {
          const std::string id = req.matches[1];
          const std::string extension = f.file.substr(f.file.find('.'));
          send_attachment(res, sessions.get(id)->download(f), "pcmdm-" + id.substr(0, 8) + extension, f.content_type);
        });
      });
    }
    http.Get(session + "/events", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { event_stream(req.matches[1], req, res); });
    });
    if (options.web_root.empty()) {
      http.Get("/", [](const httplib::Request&, httplib::Response& res) {
        res.set_content(kNoViewerPage, "text/html; charset=utf-8");
      });
    } else if (!http.set_mount_point("/", options.web_root)) {
      fail_input("--web-root " + options.web_root, "not a readable folder");
    }
    // Errors httplib answers by itself (unknown path, body too large, ...) get a JSON body too.
    http.set_error_handler(
        httplib::Server::HandlerWithResponse([this](const httplib::Request& req, httplib::Response& res) {
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          std::string message = "HTTP " + std::to_string(res.status);
          if (res.status == 404) message = "no such endpoint: " + req.method + " " + req.path;
          if (res.status == 413)
            message = "request body larger than " + std::to_string(options.limits.max_body_bytes) + " bytes";
          send_error(res, res.status, message);
          return httplib::Server::HandlerResponse::Handled;
        }));
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      std::string what = "unknown";
      try {
        std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      send_error(res, 500, "internal error: " + what);
    });
    if (options.log) {
      http.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
        options.log(req.method + " " + req.path + " " + std::to_string(res.status));
      });
    }
    http.set_payload_max_length(options.limits.max_body_bytes);
    // What the Keep-Alive header announces: the front door's limits.
    const FrontDoorOptions door = front_door_options(options.limits);
    http.set_keep_alive_max_count(size_t(door.max_requests_per_connection));
    http.set_keep_alive_timeout(std::max<time_t>(1, time_t(door.idle_seconds)));
    // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, which lets a second server bind a
    // port already in use (and silently share its connections) instead of failing.
    http.set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
    });
  }
};

MotionServer::MotionServer(MotionModel& model, ServeOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))) {
  impl_->routes();
}

MotionServer::~MotionServer() { stop(); }

int MotionServer::bind() {
  const std::string where = impl_->options.host + ":" + std::to_string(impl_->options.port);
  if (impl_->options.port == 0) {
    impl_->port = impl_->http.bind_to_any_port(impl_->options.host);
    check_input(impl_->port > 0, where, "cannot listen on any port of this address");
  } else {
    check_input(impl_->options.port > 0 && impl_->options.port < 65536, where, "port must be 1..65535");
    check_input(impl_->http.bind_to_port(impl_->options.host, impl_->options.port), where,
                "cannot listen here (address in use, or not an address of this machine)");
    impl_->port = impl_->options.port;
  }
  return impl_->port;
}

void MotionServer::listen() {
  check_input(impl_->http.listener() != INVALID_SOCKET, "serve", "bind() before listen()");
  impl_->front.run(impl_->http.listener(), [this] { impl_->http.close_listener(); });
}

void MotionServer::start() {
  bind();
  impl_->thread = std::thread([this] { listen(); });
  for (int waited = 0; !impl_->front.running(); ++waited) {
    if (waited > 10000) fail_internal("the HTTP server did not start listening within 10 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool MotionServer::running() const { return impl_->front.running(); }

void MotionServer::stop() {
  if (!impl_) return;
  impl_->sessions.close_all();
  impl_->front.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int MotionServer::port() const { return impl_->port; }

std::string find_web_root(const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!flag.empty()) {
    check_input(fs::is_regular_file(fs::path(flag) / "index.html", ec), "--web-root " + flag,
                "no index.html in this folder");
    return flag;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path dir = exe.parent_path();
  for (const fs::path& candidate : {dir / "web", dir / ".." / "web" / "dist", dir / ".." / "share" / "pcmdm" / "web"}) {
    if (fs::is_regular_file(candidate / "index.html", ec)) return fs::weakly_canonical(candidate, ec).string();
  }
  return "";
}

}  // namespace pcmdm
