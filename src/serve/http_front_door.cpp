#include "serve/http_front_door.h"

// Built against the Debian library: CMake passes its CPPHTTPLIB_* definitions (cpp-httplib.pc).
#include <httplib.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <unordered_map>
#include <vector>

#include "util/error.h"

namespace pcmdm {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kReadChunk = 64 * 1024;
constexpr size_t kMaxDrainBytes = 1 << 20;  // read and dropped after a refusal, before closing
constexpr auto kLingerTime = std::chrono::seconds(2);
constexpr auto kSweepEvery = std::chrono::milliseconds(50);
constexpr auto kAcceptPause = std::chrono::milliseconds(20);  // after EMFILE and friends

const char* reason_phrase(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 408:
      return "Request Timeout";
    case 411:
      return "Length Required";
    case 413:
      return "Payload Too Large";
    case 414:
      return "URI Too Long";
    case 431:
      return "Request Header Fields Too Large";
    case 503:
      return "Service Unavailable";
    default:
      return "Error";
  }
}

// A complete error answer that closes the connection, in the API's {"error": ...} form.
std::string error_response(int status, const std::string& message, int retry_after) {
  const std::string body =
      nlohmann::json{{"error", message}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::string r = "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) +
                  "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
                  "\r\nConnection: close\r\n";
  if (retry_after > 0) r += "Retry-After: " + std::to_string(retry_after) + "\r\n";
  return r + "\r\n" + body;
}

void address_of(int fd, bool peer, std::string& ip, int& port) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  const int rc = peer ? ::getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len)
                      : ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  if (rc != 0) return;
  char text[INET6_ADDRSTRLEN] = {0};
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    ::inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
    port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    ::inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
    port = ntohs(a->sin6_port);
  }
  ip = text;
}

// What a worker hands to httplib: reads come from the request the loop framed, writes go to the
// (non-blocking) socket, waiting at most `write_ms` for the client to take more bytes.
class FramedStream : public httplib::Stream {
 public:
  FramedStream(int fd, const std::string& request, int write_ms) : fd_(fd), in_(request), write_ms_(write_ms) {}
  bool is_readable() const override { return pos_ < in_.size(); }
  bool is_writable() const override {
    pollfd p{fd_, POLLOUT, 0};
    return ::poll(&p, 1, write_ms_) > 0 && (p.revents & POLLOUT) && !(p.revents & (POLLERR | POLLHUP));
  }
  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, in_.size() - pos_);
    std::memcpy(ptr, in_.data() + pos_, n);
    pos_ += n;
    return ssize_t(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::send(fd_, ptr + done, size - done, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        done += size_t(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, write_ms_) <= 0 || (p.revents & (POLLERR | POLLHUP))) return -1;
      } else {
        return -1;
      }
    }
    return ssize_t(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { address_of(fd_, true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address_of(fd_, false, ip, port); }
  socket_t socket() const override { return fd_; }

 private:
  int fd_;
  const std::string& in_;
  size_t pos_ = 0;
  int write_ms_;
};

struct Connection {
  enum class Phase { Reading, Dispatched, Lingering };
  int fd = -1;
  Phase phase = Phase::Reading;
  std::string in;       // received, not yet framed
  std::string request;  // the framed request a worker answers
  Clock::time_point idle_since, request_started, linger_until;
  bool started = false;        // bytes of a request have arrived
  bool continue_sent = false;  // "100 Continue" for this request
  bool peer_closed = false;    // the client shut down its side
  bool close_after = false;    // set by the worker: close once answered
  size_t drained = 0;
  int served = 0;
};

}  // namespace

struct HttpFrontDoor::Impl {
  FrontDoorOptions options;
  Handler handler;
  int epoll_fd = -1, wake_fd = -1, listen_fd = -1;
  std::atomic<bool> stopping{false}, is_running{false}, ran{false};
  std::mutex run_mutex;  // held while run() serves: the destructor waits on it
  std::atomic<int> open{0};

  // Loop thread only.
  std::unordered_map<int, std::unique_ptr<Connection>> connections;
  bool accept_paused = false;
  Clock::time_point accept_resume, last_sweep;

  // Shared with the workers.
  mutable std::mutex mutex;
  std::condition_variable work;
  std::deque<std::unique_ptr<Connection>> ready;
  std::vector<std::unique_ptr<Connection>> returned;
  int busy = 0;
  std::vector<std::thread> workers;
  std::atomic<uint64_t> answered{0}, refused_busy{0}, refused_malformed{0}, timed_out{0};

  Impl(FrontDoorOptions o, Handler h) : options(std::move(o)), handler(std::move(h)) {
    options.workers = std::max(1, options.workers);
    options.max_waiting = std::max(0, options.max_waiting);
    rlimit files{};
    if (::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur != RLIM_INFINITY)
      options.max_connections = int(std::min<rlim_t>(rlim_t(std::max(1, options.max_connections)),
                                                     files.rlim_cur > 128 ? files.rlim_cur - 64 : 64));
    wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    epoll_fd = ::epoll_create1(EPOLL_CLOEXEC);
    if (wake_fd < 0 || epoll_fd < 0) fail_internal(std::string("serve: epoll/eventfd: ") + std::strerror(errno));
  }

  ~Impl() {
    if (wake_fd >= 0) ::close(wake_fd);
    if (epoll_fd >= 0) ::close(epoll_fd);
  }

  void wake() {
    const uint64_t one = 1;
    [[maybe_unused]] ssize_t n = ::write(wake_fd, &one, sizeof one);
  }

  void watch(Connection& c) {
    epoll_event ev{};
    ev.events = EPOLLIN | EPOLLRDHUP;
    ev.data.fd = c.fd;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, c.fd, &ev);
  }

  void close_connection(int fd) {
    auto it = connections.find(fd);
    if (it == connections.end()) return;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, fd, nullptr);
    ::close(fd);
    connections.erase(it);
    --open;
  }

  // Stops reading requests from `c`: says goodbye with FIN and drops what the client still sends
  // for a moment, so that the answer is not lost to a reset.
  void linger(Connection& c, Clock::time_point now) {
    ::shutdown(c.fd, SHUT_WR);
    c.phase = Connection::Phase::Lingering;
    c.linger_until = now + kLingerTime;
    c.in.clear();
    c.in.shrink_to_fit();
  }

  void refuse(Connection& c, int status, const std::string& message, Clock::time_point now) {
    const std::string r = error_response(status, message, status == 503 ? options.retry_after_seconds : 0);
    [[maybe_unused]] ssize_t n = ::send(c.fd, r.data(), r.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    linger(c, now);
  }

  void accept_all(Clock::time_point now) {
    for (;;) {
      const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED || errno == EPROTO) continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) {  // out of descriptors or memory: try again shortly
          ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, listen_fd, nullptr);
          accept_paused = true;
          accept_resume = now + kAcceptPause;
        }
        return;
      }
      const int yes = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);  // answers go out in pieces
      auto c = std::make_unique<Connection>();
      c->fd = fd;
      c->idle_since = now;
      Connection& ref = *c;
      connections.emplace(fd, std::move(c));
      ++open;
      watch(ref);
      if (open > options.max_connections) {
        ++refused_busy;
        if (open > 2 * options.max_connections) {
          close_connection(fd);
        } else {
          refuse(ref, 503,
                 "the server is busy: " + std::to_string(options.max_connections) +
                     " connections are open; try again shortly",
                 now);
        }
      }
    }
  }

  void readable(Connection& c, Clock::time_point now) {
    char buf[kReadChunk];
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      return close_connection(c.fd);
    }
    if (c.phase == Connection::Phase::Lingering) {
      c.drained += size_t(n);
      if (n == 0 || c.drained > kMaxDrainBytes) close_connection(c.fd);
      return;
    }
    if (n == 0) {
      c.peer_closed = true;
      ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c.fd, nullptr);  // EOF stays readable: stop watching
    } else {
      c.in.append(buf, size_t(n));
    }
    frame(c, now);
  }

  // Looks at what `c` has received: waits for more, refuses, or hands a complete request on.
  void frame(Connection& c, Clock::time_point now) {
    size_t blank = 0;  // empty lines between requests are allowed (RFC 9112, 2.2)
    while (blank < c.in.size() && (c.in[blank] == '\r' || c.in[blank] == '\n')) ++blank;
    c.in.erase(0, blank);
    if (c.in.empty()) {
      if (c.peer_closed) close_connection(c.fd);
      return;
    }
    if (!c.started) {
      c.started = true;
      c.request_started = now;
    }
    const RequestFrame f = frame_request(c.in, options.framing);
    if (f.state == RequestFrame::State::Refuse) {
      ++refused_malformed;
      return refuse(c, f.status, f.message, now);
    }
    if (f.state == RequestFrame::State::NeedMore) {
      if (c.peer_closed) return close_connection(c.fd);  // it will never be complete
      if (f.headers_done && f.expect_continue && !c.continue_sent) {
        static const char kContinue[] = "HTTP/1.1 100 Continue\r\n\r\n";
        [[maybe_unused]] ssize_t n = ::send(c.fd, kContinue, sizeof kContinue - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
        c.continue_sent = true;
      }
      return;
    }
    c.request = c.in.substr(0, f.total_bytes());
    c.in.erase(0, f.total_bytes());
    if (f.expect_continue) c.request.erase(f.expect_begin, f.expect_end - f.expect_begin);  // answered here
    dispatch(c, now);
  }

  void dispatch(Connection& c, Clock::time_point now) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (int(ready.size()) + busy >= options.workers + options.max_waiting) {
        ++refused_busy;
        const std::string message = "the server is busy: all " + std::to_string(options.workers) +
                                    " request workers are answering and " + std::to_string(ready.size()) +
                                    " requests wait; try again shortly";
        c.request.clear();
        return refuse(c, 503, message, now);
      }
      if (!c.peer_closed) ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c.fd, nullptr);
      c.phase = Connection::Phase::Dispatched;
      auto it = connections.find(c.fd);
      ready.push_back(std::move(it->second));
      connections.erase(it);
      ++answered;
    }
    work.notify_one();
  }

  void worker() {
    for (;;) {
      std::unique_ptr<Connection> c;
      {
        std::unique_lock<std::mutex> lock(mutex);
        work.wait(lock, [&] { return stopping || !ready.empty(); });
        if (ready.empty()) return;  // stopping
        c = std::move(ready.front());
        ready.pop_front();
        ++busy;
      }
      const bool last = c->peer_closed || stopping || c->served + 1 >= options.max_requests_per_connection;
      bool closed = false, ok = false;
      {
        FramedStream stream(c->fd, c->request, int(options.write_seconds * 1000));
        try {
          ok = handler(stream, last, closed);
        } catch (const std::exception&) {
          ok = false;
        }
      }
      ++c->served;
      c->request.clear();
      c->request.shrink_to_fit();
      c->close_after = !ok || closed || last;
      {
        std::lock_guard<std::mutex> lock(mutex);
        --busy;
        returned.push_back(std::move(c));
      }
      wake();
    }
  }

  void take_returned(Clock::time_point now) {
    std::vector<std::unique_ptr<Connection>> back;
    {
      std::lock_guard<std::mutex> lock(mutex);
      back.swap(returned);
    }
    for (auto& owned : back) {
      Connection& c = *owned;
      connections.emplace(c.fd, std::move(owned));
      c.phase = Connection::Phase::Reading;
      c.started = c.continue_sent = false;
      c.idle_since = now;
      if (c.close_after) {
        if (c.peer_closed) {
          close_connection(c.fd);
          continue;
        }
        watch(c);
        linger(c, now);
        continue;
      }
      if (!c.peer_closed) watch(c);
      frame(c, now);  // a request the client sent behind the last one
    }
  }

  void sweep(Clock::time_point now) {
    last_sweep = now;
    if (accept_paused && now >= accept_resume) {
      accept_paused = false;
      epoll_event ev{};
      ev.events = EPOLLIN;
      ev.data.fd = listen_fd;
      ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, listen_fd, &ev);
    }
    const auto request_limit = std::chrono::duration<double>(options.request_seconds);
    const auto idle_limit = std::chrono::duration<double>(options.idle_seconds);
    std::vector<int> expired, slow;
    for (auto& [fd, c] : connections) {
      if (c->phase == Connection::Phase::Lingering) {
        if (now >= c->linger_until) expired.push_back(fd);
      } else if (c->started) {
        if (now - c->request_started > request_limit) slow.push_back(fd);
      } else if (now - c->idle_since > idle_limit) {
        expired.push_back(fd);
      }
    }
    for (int fd : expired) close_connection(fd);
    for (int fd : slow) {
      ++timed_out;
      char limit[32];
      std::snprintf(limit, sizeof limit, "%g", options.request_seconds);
      refuse(*connections.at(fd), 408, std::string("the request did not arrive in full within ") + limit + " s", now);
    }
  }

  void serve(const std::function<void()>& close_listener) {
    const int flags = ::fcntl(listen_fd, F_GETFL, 0);
    ::fcntl(listen_fd, F_SETFL, flags | O_NONBLOCK);
    ::listen(listen_fd, options.backlog);  // a listening socket takes the new backlog
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = listen_fd;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, listen_fd, &ev);
    ev.data.fd = wake_fd;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, wake_fd, &ev);
    for (int i = 0; i < options.workers; ++i) workers.emplace_back([this] { worker(); });
    last_sweep = Clock::now();
    is_running = true;

    std::vector<epoll_event> events(256);
    while (!stopping) {
      const int n = ::epoll_wait(epoll_fd, events.data(), int(events.size()), int(kSweepEvery.count()));
      const auto now = Clock::now();
      for (int i = 0; i < n; ++i) {
        const int fd = events[size_t(i)].data.fd;
        if (fd == listen_fd) {
          accept_all(now);
        } else if (fd == wake_fd) {
          uint64_t count = 0;
          [[maybe_unused]] ssize_t r = ::read(wake_fd, &count, sizeof count);
        } else if (auto it = connections.find(fd); it != connections.end()) {
          readable(*it->second, now);
        }
      }
      take_returned(now);
      if (now - last_sweep >= kSweepEvery) sweep(now);
    }

    ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, listen_fd, nullptr);
    close_listener();
    work.notify_all();
    for (auto& t : workers) t.join();
    workers.clear();
    for (auto& c : ready) ::close(c->fd), --open;
    ready.clear();
    take_returned(Clock::now());
    std::vector<int> fds;
    for (auto& [fd, c] : connections) fds.push_back(fd);
    for (int fd : fds) close_connection(fd);
    is_running = false;
  }
};

HttpFrontDoor::HttpFrontDoor(FrontDoorOptions options, Handler handler)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(handler))) {}

HttpFrontDoor::~HttpFrontDoor() {
  stop();
  std::lock_guard<std::mutex> wait_for_run(impl_->run_mutex);
}

void HttpFrontDoor::run(int listen_fd, const std::function<void()>& close_listener) {
  std::lock_guard<std::mutex> lock(impl_->run_mutex);
  check_input(!impl_->ran.exchange(true), "serve", "the front door runs once");
  if (impl_->stopping) {
    close_listener();
    return;
  }
  impl_->listen_fd = listen_fd;
  impl_->serve(close_listener);
}

void HttpFrontDoor::stop() {
  impl_->stopping = true;
  impl_->wake();
  impl_->work.notify_all();
}

bool HttpFrontDoor::running() const { return impl_->is_running; }

FrontDoorStats HttpFrontDoor::stats() const {
  FrontDoorStats s;
  s.connections = impl_->open;
  s.workers = impl_->options.workers;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    s.busy = impl_->busy;
    s.waiting = int(impl_->ready.size());
  }
  s.answered = impl_->answered;
  s.refused_busy = impl_->refused_busy;
  s.refused_malformed = impl_->refused_malformed;
  s.timed_out = impl_->timed_out;
  return s;
}

}  // namespace pcmdm
