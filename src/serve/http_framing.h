#pragma once
// Where one HTTP/1.1 request ends in a stream of bytes, decided before any worker thread sees it
// (serve/http_front_door.h reads every request in full on its event loop first). Plain C++, no
// sockets: it only looks at the bytes received so far and says "need more", "complete", or
// "refuse with this status" as early as the bytes allow: junk is refused at its first byte that
// cannot start a request line, a body over the limit as soon as its Content-Length is read.
#include <cstddef>
#include <string>
#include <string_view>

namespace pcmdm {

struct FramingLimits {
  size_t max_line_bytes = 8192;         // the request line (414 beyond)
  size_t max_header_bytes = 16 * 1024;  // request line + headers + blank line (431 beyond)
  size_t max_body_bytes = 64 * 1024;    // Content-Length (413 beyond)
};

struct RequestFrame {
  enum class State { NeedMore, Complete, Refuse };
  State state = State::NeedMore;
  bool headers_done = false;
  size_t header_bytes = 0;  // request line, headers and the blank line (once headers_done)
  size_t body_bytes = 0;    // the Content-Length (0 without one)
  // An "Expect: 100-continue" header line: [expect_begin, expect_end) of the bytes, CRLF included.
  bool expect_continue = false;
  size_t expect_begin = 0, expect_end = 0;
  int status = 0;  // Refuse: the answer (400, 411, 413, 414, 431)
  std::string message;
  size_t total_bytes() const { return header_bytes + body_bytes; }
};

// Frames the request at the start of `bytes` (leading empty lines already dropped). Only CRLF
// line ends; bodies only with Content-Length (chunked uploads are refused with 411).
RequestFrame frame_request(std::string_view bytes, const FramingLimits& limits);

}  // namespace pcmdm
