#pragma once
// The front door of `pcmdm serve`: accepts connections and reads every request in full, headers
// and body, on one event-loop thread (epoll) before any worker thread sees it. Workers only ever
// answer complete requests, so a slow client, a client that announces a body it never sends, junk
// that is not HTTP, or an idle keep-alive connection holds no worker; such connections cost a
// buffer and a file descriptor, and are answered (400/408/411/413/414/431) or closed by the loop
// itself. When every worker is busy and `max_waiting` complete requests already wait for one, the
// next request is answered 503 with Retry-After at once, and so is a connection beyond
// `max_connections`. docs/RELIABILITY.md ("Server under load") has the measurements behind it.
//
// The workers hand each request to `Handler` (cpp-httplib's request processing in serve/) over a
// stream that reads the buffered request and writes to the socket.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "serve/http_framing.h"

namespace httplib {
class Stream;
}

namespace pcmdm {

struct FrontDoorOptions {
  FramingLimits framing;
  int workers = 29;                       // threads answering complete requests
  int max_waiting = 256;                  // complete requests waiting for a worker; 503 beyond
  int max_connections = 1024;             // open connections (also capped by RLIMIT_NOFILE); 503 beyond
  double request_seconds = 10;            // first byte of a request to its last; 408 beyond
  double idle_seconds = 5;                // a connection waiting for its (next) request is closed after this
  double write_seconds = 5;               // a worker gives up on a client that takes no answer bytes this long
  int max_requests_per_connection = 100;  // keep-alive
  int retry_after_seconds = 1;            // in every 503
  int backlog = 1024;                     // listen(2) backlog (the kernel caps it at net.core.somaxconn)
};

struct FrontDoorStats {
  int connections = 0;             // open, all states
  int workers = 0;                 // threads
  int busy = 0;                    // workers answering a request now
  int waiting = 0;                 // complete requests waiting for a worker
  uint64_t answered = 0;           // requests handed to a worker
  uint64_t refused_busy = 0;       // 503: every worker busy and the waiting line full, or too many connections
  uint64_t refused_malformed = 0;  // 400/411/413/414/431 answered by the loop itself
  uint64_t timed_out = 0;          // 408: a request that did not arrive in full in time
};

class HttpFrontDoor {
 public:
  // Answers one complete request read from the stream; `close_connection`: it is the connection's
  // last (the answer must say so); sets `connection_closed` when the client asked to close.
  // Returns false when the connection is unusable afterwards.
  using Handler = std::function<bool(httplib::Stream&, bool close_connection, bool& connection_closed)>;

  HttpFrontDoor(FrontDoorOptions options, Handler handler);
  ~HttpFrontDoor();  // stop() and wait for run() to return

  // Serves connections accepted on `listen_fd` (bound and listening; made non-blocking and given
  // options.backlog here) until stop(). At stop it calls `close_listener` first, then lets every
  // worker finish the request it is answering, and closes every connection.
  void run(int listen_fd, const std::function<void()>& close_listener);
  void stop();  // from any thread, also before run()
  bool running() const;
  FrontDoorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcmdm
