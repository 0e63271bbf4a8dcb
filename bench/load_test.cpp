// A bounded load test of `pcmdm serve` on loopback (docs/RELIABILITY.md): many concurrent clients
// mixing good requests with oversize and malformed ones, slow clients, and clients that hang up
// mid-request or mid-stream. Checks every answer, that good generations equal the one made before
// the load (same seed), that the server is alive afterwards, and how its RSS moves per round.
// Every exchange has the client's budget (--timeout, 5 s): an answer that has not arrived in full
// by then counts as unanswered, a wrong answer. A 503 is a correct answer only with Retry-After.
// Reports p50/p99/max latency per request kind and the share of 503s.
// Plain C++ and POSIX sockets; scripts/load-test.sh starts the server and runs this.
// Usage: pcmdm_load_test --port P --pid SERVER_PID [--clients 24] [--requests 40] [--rounds 3] [--timeout 5]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
int port = 0;
pid_t server_pid = 0;
double timeout_seconds = 5;                // the client's budget for one exchange, connect to last byte
thread_local int last_status = 0;          // of the client's latest answer (0: none), for the tally
thread_local bool last_timed_out = false;  // the latest exchange ran out of the budget
thread_local bool missed = false;          // an exchange of this request got no (full) answer

timeval to_timeval(double seconds) {
  seconds = std::max(seconds, 0.001);
  return timeval{time_t(seconds), suseconds_t((seconds - double(time_t(seconds))) * 1e6)};
}

int connect_loopback() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const timeval tv = to_timeval(timeout_seconds);
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(uint16_t(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool send_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

// Reads until the server closes, or until `deadline` (then last_timed_out is set).
std::string read_all(int fd, Clock::time_point deadline, size_t limit = 64u << 20) {
  std::string out;
  char buf[65536];
  while (out.size() < limit) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) {
      last_timed_out = true;
      break;
    }
    const timeval tv = to_timeval(left);
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      last_timed_out = true;
      break;
    }
    if (n <= 0) break;
    out.append(buf, size_t(n));
  }
  return out;
}

Clock::time_point budget_from_now() { return Clock::now() + std::chrono::microseconds(int64_t(timeout_seconds * 1e6)); }

struct Reply {
  int status = 0;  // 0: no HTTP answer (connection closed or refused, or not within the budget)
  std::string headers, body;
  bool retry_after = false;  // has a Retry-After header
};

Reply parse_reply(const std::string& raw) {
  Reply r;
  if (raw.compare(0, 9, "HTTP/1.1 ") == 0) r.status = std::atoi(raw.c_str() + 9);
  const size_t end = raw.find("\r\n\r\n");
  if (end != std::string::npos) {
    r.headers = raw.substr(0, end + 2);
    r.body = raw.substr(end + 4);
  }
  std::string lower = r.headers;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  r.retry_after = lower.find("\r\nretry-after: ") != std::string::npos;
  if (last_timed_out) r.status = 0;  // what came was not all of it
  return r;
}

// 503 is the documented answer of a full server, and must say when to come back.
bool busy(const Reply& r) { return r.status == 503 && r.retry_after; }

std::string request(const std::string& method, const std::string& path, const std::string& body = "",
                    const std::string& content_type = "application/json") {
  std::string r = method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n";
  if (!body.empty() || method == "POST")
    r += "Content-Type: " + content_type + "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  return r + "\r\n" + body;
}

Reply exchange(const std::string& raw) {
  const auto deadline = budget_from_now();
  last_timed_out = false;
  const int fd = connect_loopback();
  if (fd < 0) {
    last_timed_out = Clock::now() >= deadline;
    last_status = 0;
    missed = true;
    return {};
  }
  Reply r;
  if (send_all(fd, raw)) r = parse_reply(read_all(fd, deadline));
  ::close(fd);
  last_status = r.status;
  missed |= r.status == 0;
  return r;
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

int threads_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  return -1;
}

const std::string kGenerate =
    R"({"prompts": [{"text": "walk forward", "seconds": 1}, {"text": "wave right hand", "seconds": 1}],)"
    R"( "steps": 4, "seed": 11, "sampler": "compositional"})";
nlohmann::json reference_joints;  // the answer to kGenerate before any load

// One kind of client: does its thing and says whether the answer was a correct one.
struct Kind {
  const char* name;
  bool (*run)(std::mt19937&);
};

bool good_model(std::mt19937&) {
  const Reply r = exchange(request("GET", "/api/model"));
  if (busy(r)) return true;
  return r.status == 200 && nlohmann::json::parse(r.body, nullptr, false).value("fps", 0.0) == 30.0;
}

bool good_generate(std::mt19937&) {
  const Reply r = exchange(request("POST", "/api/generate", kGenerate));
  if (busy(r)) return true;  // queue full: the documented answer under load
  if (r.status != 200) return false;
  const nlohmann::json j = nlohmann::json::parse(r.body, nullptr, false);
  return !j.is_discarded() && j.value("n_frames", 0) == 60 && j["joints"] == reference_joints;
}

bool session_stream(std::mt19937& rng) {
  // A session, one prompt, its event stream read a little and dropped mid-stream, then deleted.
  const Reply created = exchange(request("POST", "/api/sessions", R"({"steps": 3, "seed": 5})"));
  if (created.status == 429 || busy(created)) return true;  // too many sessions, or full: documented
  if (created.status != 200 && created.status != 201) return false;
  const std::string id = nlohmann::json::parse(created.body, nullptr, false).value("id", "");
  if (id.empty()) return false;
  const int events = connect_loopback();
  if (events < 0) return false;
  send_all(events, request("GET", "/api/sessions/" + id + "/events"));
  const Reply appended =
      exchange(request("POST", "/api/sessions/" + id + "/prompts", R"({"text": "walk forward", "seconds": 1})"));
  char buf[256];
  if (rng() % 2) ::recv(events, buf, sizeof buf, 0);  // read a little of the stream, or nothing
  ::close(events);                                    // hang up mid-stream
  const Reply deleted = exchange(request("DELETE", "/api/sessions/" + id));
  return (appended.status == 200 || busy(appended) || appended.status == 409) &&
         (deleted.status == 204 || busy(deleted));
}

bool malformed_json(std::mt19937& rng) {
  static const char* bodies[] = {"{",
                                 "[]",
                                 "{\"prompts\": 3}",
                                 "\xff\xfe\x00garbage",
                                 "{\"prompts\": [{\"text\": 1}]}",
                                 "{\"prompts\": [{\"text\": \"walk\", \"seconds\": 1e308}]}",
                                 "{\"prompts\": [{\"text\": \"walk\", \"seconds\": 1}], \"steps\": -1}"};
  const Reply r = exchange(request("POST", "/api/generate", bodies[rng() % 7]));
  return busy(r) || (r.status == 400 && r.body.find("\"error\"") != std::string::npos);
}

bool deep_nesting(std::mt19937&) {
  const std::string body = std::string(20000, '[') + std::string(20000, ']');
  const Reply r = exchange(request("POST", "/api/generate", body));
  return r.status == 400 || busy(r);
}

bool oversize_body(std::mt19937&) {
  const std::string body = "{\"prompts\": [{\"text\": \"" + std::string(200 * 1024, 'a') + "\", \"seconds\": 1}]}";
  const Reply r = exchange(request("POST", "/api/generate", body));
  return r.status == 413;
}

bool huge_content_length(std::mt19937&) {
  // Claims 10 GB and sends 10 bytes: answered 413 at once, never allocated.
  const Reply r = exchange(
      "POST /api/generate HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
      "Content-Type: application/json\r\nContent-Length: 10000000000\r\n\r\n{\"prompts\"");
  return r.status == 413;
}

bool not_http(std::mt19937& rng) {
  std::string junk(1 + rng() % 4096, '\0');
  for (char& c : junk) c = char(rng());
  const Reply r = exchange(junk + "\r\n\r\n");
  return r.status == 400 || r.status == 414 || r.status == 431;
}

bool slow_client(std::mt19937&) {
  // Dribbles a good request a few bytes at a time over about 1.5 s, then reads the answer.
  const auto deadline = budget_from_now();
  last_timed_out = false;
  const int fd = connect_loopback();
  if (fd < 0) return !(missed = true);
  const std::string raw = request("GET", "/api/model");
  for (size_t i = 0; i < raw.size(); i += 4) {
    if (!send_all(fd, raw.substr(i, 4))) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1500 * 4 / raw.size()));
  }
  const Reply r = parse_reply(read_all(fd, deadline));
  ::close(fd);
  last_status = r.status;
  missed |= r.status == 0;
  return r.status == 200 || busy(r);
}

bool hang_up_mid_request(std::mt19937& rng) {
  // Announces a body of 1000 bytes, sends part of it (or only part of the headers), and leaves.
  last_timed_out = false;
  const int fd = connect_loopback();
  if (fd < 0) return false;
  const std::string raw = request("POST", "/api/generate", kGenerate + std::string(1000 - kGenerate.size(), ' '));
  send_all(fd, raw.substr(0, 1 + rng() % (raw.size() - 1)));
  ::close(fd);
  last_status = 0;
  return true;
}

bool hang_up_mid_response(std::mt19937&) {
  // Asks for a generation and leaves before the answer.
  last_timed_out = false;
  const int fd = connect_loopback();
  if (fd < 0) return false;
  send_all(fd, request("POST", "/api/generate", kGenerate));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::close(fd);
  last_status = 0;
  return true;
}

const Kind kKinds[] = {{"good GET /api/model", good_model},
                       {"good POST /api/generate", good_generate},
                       {"session + events, hang up mid-stream", session_stream},
                       {"malformed JSON / bad fields", malformed_json},
                       {"JSON nested 20000 deep", deep_nesting},
                       {"body of 200 KiB (limit 64 KiB)", oversize_body},
                       {"Content-Length 10 GB", huge_content_length},
                       {"random bytes, not HTTP", not_http},
                       {"slow client (1.5 s per request)", slow_client},
                       {"hang up mid-request", hang_up_mid_request},
                       {"hang up before the answer", hang_up_mid_response}};
constexpr int kNumKinds = sizeof kKinds / sizeof kKinds[0];

struct Tally {
  int sent = 0, wrong = 0, unanswered = 0;
  std::vector<double> ms;       // latency of every request
  std::map<int, int> statuses;  // HTTP status of the last answer of each request (0: none)
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = size_t(std::ceil(p / 100.0 * double(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

std::string health_line() {
  const Reply h = exchange(request("GET", "/api/health"));
  const nlohmann::json j = nlohmann::json::parse(h.body, nullptr, false);
  if (j.is_discarded() || !j.contains("http")) return "health: HTTP " + std::to_string(h.status);
  return "server http " + j["http"].dump();
}

}  // namespace

int main(int argc, char** argv) {
  int clients = 24, requests = 40, rounds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (flag == "--port")
      port = v;
    else if (flag == "--pid")
      server_pid = pid_t(v);
    else if (flag == "--clients")
      clients = v;
    else if (flag == "--requests")
      requests = v;
    else if (flag == "--rounds")
      rounds = v;
    else if (flag == "--timeout")
      timeout_seconds = std::atof(argv[i + 1]);
  }
  if (port <= 0 || server_pid <= 0 || timeout_seconds <= 0) {
    std::fprintf(stderr,
                 "usage: pcmdm_load_test --port P --pid SERVER_PID [--clients N] [--requests N] [--rounds N] "
                 "[--timeout SECONDS]\n");
    return 2;
  }
  const double budget = timeout_seconds;
  timeout_seconds = 60;  // the reference generation, before any load, may take its time
  const Reply first = exchange(request("POST", "/api/generate", kGenerate));
  timeout_seconds = budget;
  if (first.status != 200) {
    std::fprintf(stderr, "load test: the first generation failed (HTTP %d): %s\n", first.status, first.body.c_str());
    return 1;
  }
  reference_joints = nlohmann::json::parse(first.body)["joints"];
  std::printf("load test: %d clients x %d requests per round, %d rounds, %d request kinds, %.1f s per exchange\n",
              clients, requests, rounds, kNumKinds, timeout_seconds);
  std::printf("round 0 (one generation): server RSS %ld KiB, %d threads\n", rss_kib(server_pid),
              threads_of(server_pid));

  std::map<std::string, Tally> total;
  int all_wrong = 0;
  for (int round = 1; round <= rounds; ++round) {
    std::mutex mu;
    std::map<std::string, Tally> tally;
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    for (int c = 0; c < clients; ++c) {
      pool.emplace_back([&, c] {
        std::mt19937 rng(uint32_t(1000 * round + c));
        for (int i = 0; i < requests; ++i) {
          const Kind& k = kKinds[(c + i * 7 + int(rng() % 3)) % kNumKinds];
          const auto start = Clock::now();
          last_status = 0;
          last_timed_out = missed = false;
          const bool ok = k.run(rng);
          const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
          std::lock_guard<std::mutex> lock(mu);
          Tally& t = tally[k.name];
          ++t.sent;
          t.wrong += !ok;
          t.unanswered += !ok && missed;
          ++t.statuses[last_status];
          t.ms.push_back(ms);
        }
      });
    }
    for (auto& t : pool) t.join();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::this_thread::sleep_for(std::chrono::seconds(1));  // let hung-up connections be reaped
    int sent = 0, wrong = 0, unanswered = 0, busy_answers = 0;
    for (auto& [name, t] : tally) {
      sent += t.sent, wrong += t.wrong, unanswered += t.unanswered;
      busy_answers += t.statuses.count(503) ? t.statuses.at(503) : 0;
      Tally& all = total[name];
      all.sent += t.sent, all.wrong += t.wrong, all.unanswered += t.unanswered;
      all.ms.insert(all.ms.end(), t.ms.begin(), t.ms.end());
      for (auto [status, n] : t.statuses) all.statuses[status] += n;
    }
    all_wrong += wrong;
    const bool alive = ::kill(server_pid, 0) == 0;
    std::printf(
        "round %d: %d requests in %.1f s, %d wrong answers (%d unanswered within %.1f s), 503 x %d; "
        "server %s, RSS %ld KiB, %d threads\n",
        round, sent, seconds, wrong, unanswered, timeout_seconds, busy_answers, alive ? "alive" : "GONE",
        rss_kib(server_pid), threads_of(server_pid));
    if (!alive) return 1;
    std::printf("  %s\n", health_line().c_str());
  }
  std::printf("%-38s %6s %6s %6s %8s %8s %8s %6s  %s\n", "request kind", "sent", "wrong", "unansw", "p50", "p99", "max",
              "503", "answers (HTTP status x count)");
  int sent = 0, busy_answers = 0;
  for (auto& [name, t] : total) {
    std::string answers;
    for (auto [status, n] : t.statuses)
      answers += (status ? std::to_string(status) : "none") + "x" + std::to_string(n) + " ";
    const int n503 = t.statuses.count(503) ? t.statuses.at(503) : 0;
    sent += t.sent, busy_answers += n503;
    std::printf("%-38s %6d %6d %6d %6.0fms %6.0fms %6.0fms %5.1f%%  %s\n", name.c_str(), t.sent, t.wrong, t.unanswered,
                percentile(t.ms, 50), percentile(t.ms, 99), percentile(t.ms, 100), t.sent ? 100.0 * n503 / t.sent : 0.0,
                answers.c_str());
  }
  std::printf("all kinds: %d requests, %d wrong, 503 share %.1f%%\n", sent, all_wrong,
              sent ? 100.0 * busy_answers / sent : 0.0);
  timeout_seconds = 60;
  const Reply last = exchange(request("POST", "/api/generate", kGenerate));
  const bool same = last.status == 200 && nlohmann::json::parse(last.body)["joints"] == reference_joints;
  std::printf("after the load: generation %s the one before it\n", same ? "equals" : "DIFFERS FROM");
  return all_wrong == 0 && same ? 0 : 1;
}
