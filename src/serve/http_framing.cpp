#include "serve/http_framing.h"

#include <algorithm>
#include <cctype>

namespace pcmdm {
namespace {

constexpr size_t kMaxMethodChars = 16;

RequestFrame refuse(int status, std::string message) {
  RequestFrame f;
  f.state = RequestFrame::State::Refuse;
  f.status = status;
  f.message = std::move(message);
  return f;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool is_token_char(unsigned char c) {
  return c > 0x20 && c < 0x7f && std::string_view("()<>@,;:\\\"/[]?={}").find(char(c)) == std::string_view::npos;
}

// Checks as much of "METHOD SP TARGET SP HTTP/1.x" as has arrived; "" when nothing is wrong yet.
std::string bad_request_line(std::string_view line, bool complete) {
  size_t i = 0;
  while (i < line.size() && line[i] >= 'A' && line[i] <= 'Z') ++i;
  if (i < line.size() && line[i] != ' ') return "not an HTTP request (the request line must start with a method)";
  if (i > kMaxMethodChars) return "not an HTTP request (no method this long)";
  if (i == line.size()) return complete ? "not an HTTP request (no target)" : "";
  if (i == 0) return "not an HTTP request (the request line must start with a method)";
  const size_t target = ++i;
  while (i < line.size() && line[i] != ' ') {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c < 0x21 || c == 0x7f) return "not an HTTP request (control characters in the target)";
    ++i;
  }
  if (i == line.size()) return complete ? "not an HTTP request (no HTTP version)" : "";
  if (i == target) return "not an HTTP request (empty target)";
  const std::string_view version = line.substr(i + 1);
  const std::string_view expected = "HTTP/1.";
  const size_t n = std::min(version.size(), expected.size());
  if (version.substr(0, n) != expected.substr(0, n)) return "not an HTTP/1.x request";
  if (version.size() > expected.size() + 1) return "not an HTTP/1.x request";
  if (version.size() == expected.size() + 1 && !std::isdigit(static_cast<unsigned char>(version.back())))
    return "not an HTTP/1.x request";
  if (complete && version.size() != expected.size() + 1) return "not an HTTP/1.x request";
  return "";
}

}  // namespace

RequestFrame frame_request(std::string_view bytes, const FramingLimits& limits) {
  const size_t line_end = bytes.find("\r\n");
  std::string_view line = bytes.substr(0, std::min(line_end, bytes.size()));
  if (line_end == std::string_view::npos && !line.empty() && line.back() == '\r') line.remove_suffix(1);  // CR, LF owed
  if (line.size() > limits.max_line_bytes)
    return refuse(414, "request line longer than " + std::to_string(limits.max_line_bytes) + " bytes");
  if (std::string bad = bad_request_line(line, line_end != std::string_view::npos); !bad.empty())
    return refuse(400, bad);
  if (line_end == std::string_view::npos) return {};

  // The header block ends at the first empty line (the request line's CRLF may start it).
  const size_t blank = bytes.find("\r\n\r\n", line_end);
  if (blank == std::string_view::npos) {
    if (bytes.size() > limits.max_header_bytes)
      return refuse(431, "request headers longer than " + std::to_string(limits.max_header_bytes) + " bytes");
    return {};
  }
  RequestFrame f;
  f.headers_done = true;
  f.header_bytes = blank + 4;
  if (f.header_bytes > limits.max_header_bytes)
    return refuse(431, "request headers longer than " + std::to_string(limits.max_header_bytes) + " bytes");

  bool have_length = false;
  for (size_t pos = line_end + 2; pos < blank + 2;) {
    const size_t end = bytes.find("\r\n", pos);
    const std::string_view header = bytes.substr(pos, end - pos);
    const size_t colon = header.find(':');
    if (colon == std::string_view::npos || colon == 0)
      return refuse(400, "malformed header line (expected \"Name: value\")");
    const std::string_view name = header.substr(0, colon), value = trim(header.substr(colon + 1));
    if (!std::all_of(name.begin(), name.end(), [](char c) { return is_token_char(static_cast<unsigned char>(c)); }))
      return refuse(400, "malformed header name");
    if (iequals(name, "Content-Length")) {
      if (value.empty() || value.size() > 19 ||
          !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return refuse(400, "Content-Length is not a number");
      const size_t length = std::stoull(std::string(value));
      if (have_length && length != f.body_bytes) return refuse(400, "two different Content-Length headers");
      have_length = true;
      f.body_bytes = length;
    } else if (iequals(name, "Transfer-Encoding")) {
      return refuse(411, "send the request body with a Content-Length (Transfer-Encoding is not supported)");
    } else if (iequals(name, "Expect") && iequals(value, "100-continue")) {
      f.expect_continue = true;
      f.expect_begin = pos;
      f.expect_end = end + 2;
    }
    pos = end + 2;
  }
  if (f.body_bytes > limits.max_body_bytes)
    return refuse(413, "request body larger than " + std::to_string(limits.max_body_bytes) + " bytes");
  f.state = bytes.size() >= f.total_bytes() ? RequestFrame::State::Complete : RequestFrame::State::NeedMore;
  return f;
}

}  // namespace pcmdm
