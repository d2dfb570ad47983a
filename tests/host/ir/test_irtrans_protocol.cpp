#include <CppUTest/TestHarness.h>

#include <string_view>

#include "coopnav/ir/irtrans_protocol.hpp"

using namespace coopnav::ir;

TEST_GROUP(IrTransProtocol) {
  char buffer[kMaxLineBytes] = {};
  std::string_view formatted(std::size_t n) const { return {buffer, n}; }
};

TEST(IrTransProtocol, FormatsASendRequest) {
  const std::size_t n = format_send_request("robosapien", "walk_forward", buffer, sizeof buffer);
  CHECK(formatted(n) == "Asnd robosapien,walk_forward\n");
}

TEST(IrTransProtocol, RefusesNamesThatWouldBreakTheLine) {
  LONGS_EQUAL(0, format_send_request("robo sapien", "stop", buffer, sizeof buffer));
  LONGS_EQUAL(0, format_send_request("robosapien", "a,b", buffer, sizeof buffer));
  LONGS_EQUAL(0, format_send_request("", "stop", buffer, sizeof buffer));
}

TEST(IrTransProtocol, RefusesARequestThatDoesNotFit) {
  char small[10];
  LONGS_EQUAL(0, format_send_request("robosapien", "stop", small, sizeof small));
}

TEST(IrTransProtocol, ParsesASendRequestWithOrWithoutCarriageReturn) {
  for (std::string_view line : {std::string_view("Asnd robosapien,stop"), std::string_view("Asnd robosapien,stop\r")}) {
    const ParsedRequest r = parse_request(line);
    CHECK(r.kind == RequestParse::kSend);
    CHECK(r.remote == "robosapien");
    CHECK(r.command == "stop");
  }
}

TEST(IrTransProtocol, TellsAnUnknownVerbFromAMalformedLine) {
  CHECK(parse_request("Alearn robosapien,stop").kind == RequestParse::kUnknownVerb);
  CHECK(parse_request("snd robosapien,stop").kind == RequestParse::kMalformed);  // no 'A'
  CHECK(parse_request("Asnd robosapien").kind == RequestParse::kMalformed);      // no comma
  CHECK(parse_request("Asnd ,stop").kind == RequestParse::kMalformed);           // empty remote
  CHECK(parse_request("").kind == RequestParse::kMalformed);
}

TEST(IrTransProtocol, OkReplyCarriesItsOwnLength) {
  const std::size_t n = format_reply("", buffer, sizeof buffer);
  CHECK(formatted(n) == "**00018 RESULT OK\n");
  LONGS_EQUAL(18, n);
}

TEST(IrTransProtocol, ErrorReplyRoundTrips) {
  const std::size_t n = format_reply("Remote tv not found", buffer, sizeof buffer);
  const ParsedReply r = parse_reply(formatted(n));
  CHECK(r.kind == ReplyParse::kError);
  CHECK(r.error == "Remote tv not found");
}

TEST(IrTransProtocol, ReplyWithAWrongLengthFieldIsMalformed) {
  CHECK(parse_reply("**00018 RESULT OK\n").kind == ReplyParse::kOk);
  CHECK(parse_reply("**00019 RESULT OK\n").kind == ReplyParse::kMalformed);
  CHECK(parse_reply("**0001x RESULT OK\n").kind == ReplyParse::kMalformed);
  CHECK(parse_reply("**00017 RESULT OK").kind == ReplyParse::kMalformed);  // no newline
}
