// The bytes `pcmdm serve`'s front door reads from a socket before any worker sees them
// (serve/http_framing.h). frame_request never throws; what is checked are the promises the event
// loop relies on to hand a worker exactly one request and to refuse early:
// - a complete frame lies inside the bytes, its headers end with the blank line and fit the limits;
// - every shorter prefix of a complete request needs more (never complete, never refused), and any
//   bytes after it change nothing (pipelined requests follow it);
// - a refusal is final: more bytes never turn a refused prefix into a request;
// - a refusal carries one of the statuses the front door answers, with a message.
// The first byte picks the limits: small ones so that 414/431/413 are within reach of mutations,
// and the server's own.
#include <string_view>

#include "fuzz_input.h"
#include "serve/http_framing.h"

namespace {

using pcmdm::FramingLimits;
using pcmdm::RequestFrame;
using pcmdm::frame_request;
using pcmdm::fuzz::finding;

bool same_frame(const RequestFrame& a, const RequestFrame& b) {
  return a.state == b.state && a.headers_done == b.headers_done && a.header_bytes == b.header_bytes &&
         a.body_bytes == b.body_bytes && a.expect_continue == b.expect_continue &&
         a.expect_begin == b.expect_begin && a.expect_end == b.expect_end && a.status == b.status;
}

void check_refusal(const RequestFrame& f) {
  if (f.status != 400 && f.status != 411 && f.status != 413 && f.status != 414 && f.status != 431)
    finding("refused with status " + std::to_string(f.status));
  if (f.message.empty()) finding("refused without a message");
}

void check_complete(std::string_view bytes, const RequestFrame& f, const FramingLimits& limits) {
  if (!f.headers_done) finding("complete before the headers are done");
  if (f.total_bytes() > bytes.size()) finding("complete frame longer than the bytes");
  if (f.header_bytes < 4 || bytes.substr(f.header_bytes - 4, 4) != "\r\n\r\n")
    finding("headers do not end with a blank line");
  if (f.header_bytes > limits.max_header_bytes) finding("headers over the limit accepted");
  if (f.body_bytes > limits.max_body_bytes) finding("body over the limit accepted");
  if (f.expect_continue && (f.expect_begin >= f.expect_end || f.expect_end > f.header_bytes))
    finding("Expect header outside the headers");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  FramingLimits limits;
  if (data[0] % 2 == 0) {
    limits.max_line_bytes = 48;
    limits.max_header_bytes = 160;
    limits.max_body_bytes = 64;
  }
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const RequestFrame whole = frame_request(bytes, limits);
  if (whole.state == RequestFrame::State::Refuse) check_refusal(whole);
  if (whole.state == RequestFrame::State::Complete) check_complete(bytes, whole, limits);

  // Prefixes: every one up to 1 KiB, then a spread of them (the check is quadratic otherwise).
  const size_t stride = bytes.size() <= 1024 ? 1 : bytes.size() / 256;
  bool refused_before = false;
  for (size_t n = 0; n < bytes.size(); n += stride) {
    const RequestFrame part = frame_request(bytes.substr(0, n), limits);
    if (part.state == RequestFrame::State::Refuse) {
      check_refusal(part);
      refused_before = true;
    } else if (refused_before) {
      finding("a refused prefix became acceptable with more bytes");
    }
    if (whole.state == RequestFrame::State::Complete && n < whole.total_bytes() &&
        part.state != RequestFrame::State::NeedMore)
      finding("a prefix of a complete request did not need more");
    if (whole.state == RequestFrame::State::Complete && n >= whole.total_bytes() && !same_frame(part, whole))
      finding("bytes after a complete request changed its frame");
  }
  if (refused_before && whole.state != RequestFrame::State::Refuse)
    finding("a refused prefix became acceptable with more bytes");
  return 0;
}
