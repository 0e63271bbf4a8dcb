// The server's connections under pressure (serve/http_front_door.h), on loopback with raw sockets:
// connections that stall, idle or send junk hold no worker; a full server says 503 with
// Retry-After at once; a burst of connections fits the listen backlog; keep-alive, pipelining and
// "Expect: 100-continue" still work. No test here measures time: each checks what was answered
// while the stalled connections were still open and unanswered.
#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "serve_fixture.h"

namespace pcmdm::testing {
namespace {

using nlohmann::json;

// A raw loopback connection; every read is bounded (30 s) so that a broken server fails the test
// instead of hanging it.
class Raw {
 public:
  explicit Raw(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    timeval tv{30, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~Raw() { ::close(fd_); }
  Raw(const Raw&) = delete;
  Raw& operator=(const Raw&) = delete;
  bool connected() const { return connected_; }

  bool send(const std::string& s) {
    size_t done = 0;
    while (done < s.size()) {
      const ssize_t n = ::send(fd_, s.data() + done, s.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += size_t(n);
    }
    return true;
  }
  // Everything until the server closes (or 30 s pass).
  std::string read_to_end() {
    std::string out;
    char buf[65536];
    for (ssize_t n; (n = ::recv(fd_, buf, sizeof buf, 0)) > 0;) out.append(buf, size_t(n));
    return out;
  }
  // One response with a Content-Length body (keep-alive); "" when the connection ends first.
  std::string read_response() {
    for (;;) {
      const size_t end = pending_.find("\r\n\r\n");
      if (end != std::string::npos) {
        size_t length = 0;
        const size_t at = lowercase(pending_.substr(0, end)).find("content-length:");
        if (at != std::string::npos) length = std::stoul(pending_.substr(at + 15));
        if (pending_.size() >= end + 4 + length) {
          std::string r = pending_.substr(0, end + 4 + length);
          pending_.erase(0, r.size());
          return r;
        }
      }
      char buf[65536];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return "";
      pending_.append(buf, size_t(n));
    }
  }
  // Reads the bytes that have arrived, without waiting; "closed" when the server closed.
  std::string arrived() {
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) return "closed";
    if (n < 0) return (errno == EAGAIN || errno == EWOULDBLOCK) ? "" : "error";
    return std::string(buf, size_t(n));
  }

  // What arrives until `needle` is among it (at most 30 s of polling), without waiting for the end.
  std::string wait_for(const std::string& needle) {
    std::string got;
    for (int i = 0; i < 1500 && got.find(needle) == std::string::npos; ++i) {
      const std::string more = arrived();
      if (more == "closed" || more == "error") break;
      got += more;
      if (more.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return got;
  }

  static std::string lowercase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

 private:
  int fd_;
  bool connected_ = false;
  std::string pending_;
};

int status_of(const std::string& response) {
  return response.compare(0, 9, "HTTP/1.1 ") == 0 ? std::atoi(response.c_str() + 9) : 0;
}

std::string body_of(const std::string& response) {
  const size_t end = response.find("\r\n\r\n");
  return end == std::string::npos ? "" : response.substr(end + 4);
}

std::string get(const std::string& path, bool close = true) {
  return "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + (close ? "Connection: close\r\n" : "") + "\r\n";
}

std::string post(const std::string& path, const std::string& body) {
  return "POST " + path +
         " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Type: application/json\r\n"
         "Content-Length: " +
         std::to_string(body.size()) + "\r\n\r\n" + body;
}

std::string exchange(int port, const std::string& request) {
  Raw c(port);
  EXPECT_TRUE(c.connected());
  c.send(request);
  return c.read_to_end();
}

// Limits under which stalled connections would hold their worker for the whole test, were they
// given one: a request may take 10 minutes to arrive, an idle connection may stay as long.
ServeLimits patient_limits(int workers) {
  ServeLimits l = test_limits();
  l.http_workers = workers;
  l.request_timeout_seconds = 600;
  l.idle_connection_seconds = 600;
  return l;
}

TEST(ServeFrontDoor, StalledConnectionsHoldNoWorker) {
  // 40 connections that never finish their request: more than the 27 threads the old pool had
  // (which then answered everyone else only as its 5 s read timeouts freed them), and far more
  // than the 2 workers here.
  LiveServer s(patient_limits(2));
  std::vector<std::unique_ptr<Raw>> stalled;
  for (int i = 0; i < 40; ++i) {
    stalled.push_back(std::make_unique<Raw>(s.port()));
    ASSERT_TRUE(stalled.back()->connected());
    if (i % 3 == 0) stalled.back()->send("POST /api/generate HTTP/1.1\r\nHost: x\r\nContent-Le");        // headers cut
    if (i % 3 == 1) stalled.back()->send(post("/api/generate", std::string(1000, ' ')).substr(0, 150));  // body owed
    // i % 3 == 2: connected, nothing sent
  }
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  std::string r = exchange(s.port(), post("/api/generate", deep));
  EXPECT_EQ(status_of(r), 400) << r;
  r = exchange(s.port(), post("/api/generate", "{\"prompts\": 3}"));
  EXPECT_EQ(status_of(r), 400) << r;
  EXPECT_NE(body_of(r).find("prompts"), std::string::npos) << r;
  r = exchange(s.port(), get("/api/model"));
  EXPECT_EQ(status_of(r), 200) << r.substr(0, 200);
  // 10 GB announced, 10 bytes sent: 413 at once, not after reading (or waiting for) the body.
  r = exchange(s.port(), "POST /api/generate HTTP/1.1\r\nHost: x\r\nContent-Length: 10000000000\r\n\r\n{\"prompts\"");
  EXPECT_EQ(status_of(r), 413) << r;
  EXPECT_NE(body_of(r).find("larger than 65536 bytes"), std::string::npos) << r;
  // All of that was answered while every stalled connection was still open and unanswered.
  for (size_t i = 0; i < stalled.size(); ++i) EXPECT_EQ(stalled[i]->arrived(), "") << "stalled connection " << i;
  const json health = s.get("/api/health").json;
  EXPECT_GE(health["http"]["connections"].get<int>(), 40) << health;
}

TEST(ServeFrontDoor, IdleKeepAliveConnectionsHoldNoWorker) {
  // 30 clients keep their connection open after an answer; one worker serves them all and more.
  LiveServer s(patient_limits(1));
  std::vector<std::unique_ptr<Raw>> idle;
  for (int i = 0; i < 30; ++i) {
    idle.push_back(std::make_unique<Raw>(s.port()));
    ASSERT_TRUE(idle.back()->send(get("/api/health", false)));
    const std::string r = idle.back()->read_response();
    ASSERT_EQ(status_of(r), 200) << "connection " << i << ": " << r;
  }
  const std::string r = exchange(s.port(), get("/api/model"));
  EXPECT_EQ(status_of(r), 200) << r.substr(0, 200);
  for (auto& c : idle) EXPECT_EQ(c->arrived(), "");  // still open: they were not closed to make room
  // And each of them can go on with its next request.
  ASSERT_TRUE(idle[7]->send(get("/api/health")));
  EXPECT_EQ(status_of(idle[7]->read_response()), 200);
}

TEST(ServeFrontDoor, AFullServerSays503WithRetryAfterAtOnce) {
  ServeLimits l = patient_limits(1);
  l.max_waiting_requests = 0;
  LiveServer s(l);
  const std::string id = s.new_session();
  // The one worker streams this session's events until the server stops. (The worker that just
  // answered may not be free yet: then this is the 503 itself, and the stream is asked again.)
  std::unique_ptr<Raw> events;
  std::string hello;
  for (int attempt = 0; attempt < 100 && hello.find(": connected") == std::string::npos; ++attempt) {
    events = std::make_unique<Raw>(s.port());
    ASSERT_TRUE(events->send(get("/api/sessions/" + id + "/events")));
    hello = events->wait_for(": connected");  // the worker is in the stream
  }
  ASSERT_NE(hello.find(": connected"), std::string::npos) << hello;
  const std::string r = exchange(s.port(), get("/api/model"));
  EXPECT_EQ(status_of(r), 503) << r;
  EXPECT_NE(Raw::lowercase(r).find("\r\nretry-after: 1\r\n"), std::string::npos) << r;
  EXPECT_NE(body_of(r).find("the server is busy"), std::string::npos) << r;
}

TEST(ServeFrontDoor, JunkIsAnswered400AndTheConnectionClosed) {
  LiveServer s;
  std::mt19937 rng(7);
  std::string junk(3000, '\0');
  for (char& c : junk) c = char(rng());
  junk[0] = '\x01';                                             // whatever follows, it cannot start a request line
  const std::string r = exchange(s.port(), junk + "\r\n\r\n");  // read_to_end: the server closed
  EXPECT_EQ(status_of(r), 400) << r;
  EXPECT_NE(body_of(r).find("not an HTTP request"), std::string::npos) << r;
}

TEST(ServeFrontDoor, ARequestThatNeverCompletesIsAnswered408) {
  ServeLimits l = test_limits();
  l.request_timeout_seconds = 0.2;
  LiveServer s(l);
  Raw c(s.port());
  c.send("POST /api/generate HTTP/1.1\r\nHost: x\r\nContent-Length: 100\r\n\r\n{\"prom");
  const std::string r = c.read_to_end();
  EXPECT_EQ(status_of(r), 408) << r;
  EXPECT_NE(body_of(r).find("did not arrive in full"), std::string::npos) << r;
}

TEST(ServeFrontDoor, KeepAlivePipeliningAndExpectContinueWork) {
  LiveServer s;
  Raw c(s.port());
  ASSERT_TRUE(c.send(get("/api/health", false) + get("/api/model", false) + get("/api/health", true)));
  EXPECT_EQ(status_of(c.read_response()), 200);
  const std::string model = c.read_response();
  EXPECT_EQ(status_of(model), 200);
  EXPECT_EQ(json::parse(body_of(model))["fps"], 30.0);
  const std::string last = c.read_response();
  EXPECT_EQ(status_of(last), 200);
  EXPECT_NE(Raw::lowercase(last).find("connection: close"), std::string::npos) << last;
  EXPECT_EQ(c.read_to_end(), "");  // and closed

  Raw e(s.port());
  const std::string body = R"({"seed": 3})";
  ASSERT_TRUE(
      e.send("POST /api/sessions HTTP/1.1\r\nHost: x\r\nConnection: close\r\nExpect: 100-continue\r\n"
             "Content-Length: " +
             std::to_string(body.size()) + "\r\n\r\n"));
  EXPECT_EQ(e.wait_for("\r\n\r\n"), "HTTP/1.1 100 Continue\r\n\r\n");
  ASSERT_TRUE(e.send(body));
  const std::string created = e.read_to_end();
  EXPECT_EQ(status_of(created), 201) << created;
  EXPECT_EQ(created.find("100 Continue"), std::string::npos) << "a second 100 Continue: " << created;
}

// The listening socket's backlog, read from the kernel (TCP_INFO on a listening socket reports
// its maximum accept queue in tcpi_sacked); -1 when not found.
int listen_backlog_of(int port) {
  DIR* dir = ::opendir("/proc/self/fd");
  if (!dir) return -1;
  int backlog = -1;
  while (dirent* e = ::readdir(dir)) {
    const int fd = std::atoi(e->d_name);
    int listening = 0;
    socklen_t len = sizeof listening;
    if (fd <= 2 || ::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &len) != 0 || !listening) continue;
    sockaddr_in addr{};
    len = sizeof addr;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0 || ntohs(addr.sin_port) != port) continue;
    tcp_info info{};
    len = sizeof info;
    if (::getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &len) == 0) backlog = int(info.tcpi_sacked);
  }
  ::closedir(dir);
  return backlog;
}

TEST(ServeFrontDoor, ABurstOfConnectionsFitsTheListenBacklog) {
  LiveServer s;
  // cpp-httplib listens with a backlog of 5: a burst of connects beyond it waited for SYN
  // retransmissions (1 s, 3 s, 7 s ...).
  EXPECT_GE(listen_backlog_of(s.port()), 128);
  // 120 clients at once, all answered.
  std::vector<int> statuses(120, -1);
  std::vector<std::thread> clients;
  for (int i = 0; i < 120; ++i)
    clients.emplace_back([&, i] {
      statuses[size_t(i)] = status_of(exchange(s.port(), i % 2 ? get("/api/health") : post("/api/generate", "{")));
    });
  for (auto& t : clients) t.join();
  for (int i = 0; i < 120; ++i) EXPECT_EQ(statuses[size_t(i)], i % 2 ? 200 : 400) << "client " << i;
}

}  // namespace
}  // namespace pcmdm::testing
