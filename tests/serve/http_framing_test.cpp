// Where a request ends, decided before a worker sees it (serve/http_framing.h): complete requests
// are framed to the byte, and junk, oversize bodies and unsupported framing are refused as early
// as the bytes allow.
#include "serve/http_framing.h"

#include <gtest/gtest.h>

#include <string>

namespace pcmdm {
namespace {

using State = RequestFrame::State;

RequestFrame frame(const std::string& bytes, FramingLimits limits = {}) { return frame_request(bytes, limits); }

TEST(HttpFraming, CompleteRequestsAreFramedToTheByte) {
  const std::string get = "GET /api/model HTTP/1.1\r\nHost: x\r\n\r\n";
  RequestFrame f = frame(get + "GET /next HTTP/1.1\r\n");  // a pipelined request behind it
  EXPECT_EQ(f.state, State::Complete);
  EXPECT_EQ(f.total_bytes(), get.size());

  const std::string post = "POST /api/generate HTTP/1.1\r\ncontent-length: 7\r\n\r\n";
  f = frame(post + "{\"a\":1");
  EXPECT_EQ(f.state, State::NeedMore);
  EXPECT_TRUE(f.headers_done);
  EXPECT_EQ(f.body_bytes, 7u);
  f = frame(post + "{\"a\":1}" + "junk after");
  EXPECT_EQ(f.state, State::Complete);
  EXPECT_EQ(f.total_bytes(), post.size() + 7);

  EXPECT_EQ(frame("GET / HTTP/1.0\r\n\r\n").state, State::Complete);
}

TEST(HttpFraming, PartialRequestsNeedMore) {
  for (const std::string partial :
       {"G", "GET", "GET ", "GET /api", "GET /api HTTP/1", "GET /api HTTP/1.1\r\n", "GET /api HTTP/1.1\r\nHost: x\r\n"})
    EXPECT_EQ(frame(partial).state, State::NeedMore) << partial;
}

TEST(HttpFraming, EveryPrefixOfAGoodRequestNeedsMore) {
  // A slow client's request arrives a few bytes at a time, cut anywhere (also between CR and LF).
  const std::string body = R"({"text": "walk forward", "seconds": 1})";
  for (const std::string request :
       {std::string("GET /api/model HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n"),
        "POST /api/sessions/ab12/prompts HTTP/1.1\r\nContent-Length: " + std::to_string(body.size()) +
            "\r\nExpect: 100-continue\r\n\r\n" + body}) {
    for (size_t n = 1; n < request.size(); ++n)
      EXPECT_EQ(frame(request.substr(0, n)).state, State::NeedMore) << n << " bytes of " << request;
    EXPECT_EQ(frame(request).state, State::Complete) << request;
  }
}

TEST(HttpFraming, BodyOverTheLimitIsRefusedAsSoonAsItsLengthIsRead) {
  // 10 GB announced, 10 bytes sent: refused without waiting for (or reading) the body.
  RequestFrame f = frame("POST /api/generate HTTP/1.1\r\nContent-Length: 10000000000\r\n\r\n{\"prompts\"");
  EXPECT_EQ(f.state, State::Refuse);
  EXPECT_EQ(f.status, 413);
  EXPECT_NE(f.message.find("65536"), std::string::npos) << f.message;
  FramingLimits small;
  small.max_body_bytes = 10;
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 11\r\n\r\n", small).status, 413);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 10\r\n\r\n", small).state, State::NeedMore);
}

TEST(HttpFraming, JunkIsRefusedAtItsFirstImpossibleByte) {
  EXPECT_EQ(frame("\xff").status, 400);
  EXPECT_EQ(frame(std::string("\0\x01", 2)).status, 400);
  EXPECT_EQ(frame("get / HTTP/1.1\r\n\r\n").status, 400);
  EXPECT_EQ(frame("GET  / HTTP/1.1\r\n\r\n").status, 400);  // empty target
  EXPECT_EQ(frame("GET /a\x01 HTTP/1.1").status, 400);
  EXPECT_EQ(frame("GET / HTTP/2.0\r\n\r\n").status, 400);
  EXPECT_EQ(frame("GET / SMTP").status, 400);
  EXPECT_EQ(frame("GET /\r\n\r\n").status, 400);
  EXPECT_EQ(frame("ABCDEFGHIJKLMNOPQRSTUVWXYZ").status, 400);  // no method this long
  EXPECT_EQ(frame("GET / HTTP/1.1\r\nno colon here\r\n\r\n").status, 400);
  EXPECT_EQ(frame("GET / HTTP/1.1\r\nBad Name: x\r\n\r\n").status, 400);
}

TEST(HttpFraming, UnusableLengthsAndChunkedBodiesAreRefused) {
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 12a\r\n\r\n").status, 400);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: -1\r\n\r\n").status, 400);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 99999999999999999999\r\n\r\n").status, 400);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\n").status, 400);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 1\r\n\r\nx").state, State::Complete);
  EXPECT_EQ(frame("POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n").status, 411);
}

TEST(HttpFraming, OverlongLinesAndHeadersAreRefused) {
  FramingLimits l;
  EXPECT_EQ(frame("GET /" + std::string(l.max_line_bytes, 'a')).status, 414);
  EXPECT_EQ(frame("GET / HTTP/1.1\r\nX: " + std::string(l.max_header_bytes, 'a')).status, 431);
  EXPECT_EQ(frame("GET / HTTP/1.1\r\nX: " + std::string(l.max_header_bytes, 'a') + "\r\n\r\n").status, 431);
}

TEST(HttpFraming, ExpectContinueIsLocatedForTheLoopToAnswer) {
  const std::string head = "POST /api/sessions HTTP/1.1\r\nHost: x\r\n";
  const std::string expect = "Expect: 100-continue\r\n";
  const RequestFrame f = frame(head + expect + "Content-Length: 2\r\n\r\n");
  EXPECT_EQ(f.state, State::NeedMore);
  EXPECT_TRUE(f.expect_continue);
  EXPECT_EQ(f.expect_begin, head.size());
  EXPECT_EQ(f.expect_end, head.size() + expect.size());
}

}  // namespace
}  // namespace pcmdm
