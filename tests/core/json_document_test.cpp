#include <catch2/catch.hpp>

#include "core/json_document.h"

using namespace animconv;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("values are located by line and column") {
  auto doc = JsonDocument::parseText("{\n  \"a\": [1,\n        {\"b\": \"x\"}]\n}\n", "t.json");
  JsonNode b = doc->root()["a"].at(1)["b"];
  REQUIRE(b.path() == "a[1].b");
  REQUIRE(b.loc().toString() == "t.json:3:15");
  REQUIRE(doc->root()["a"].at(0).loc().toString() == "t.json:2:9");
}

TEST_CASE("a type error names file, line, column, path and what was expected") {
  auto doc = JsonDocument::parseText("{\"agents\": [{}, {\"voice\": 12}]}", "s.json");
  auto msg = errorOf([&] { doc->root()["agents"].at(1)["voice"].asString(); });
  REQUIRE(msg == "s.json:1:27: agents[1].voice: expected a string, found a number");
}

TEST_CASE("a missing field is reported at its object") {
  auto doc = JsonDocument::parseText("{\n \"x\": {\"y\": 1}\n}", "m.json");
  auto msg = errorOf([&] { doc->root()["x"]["z"]; });
  REQUIRE(msg == "m.json:2:7: x: missing required field 'z'");
}

TEST_CASE("a syntax error points at the offending token") {
  auto msg = errorOf([] { JsonDocument::parseText("{\n  \"a\": 1\n  \"b\": 2\n}", "e.json"); });
  REQUIRE(msg.rfind("e.json:3:3: invalid JSON: syntax error", 0) == 0);
}

TEST_CASE("a number beyond a double's range is bad input at the number, not a library exception") {
  const std::string msg = errorOf([] { JsonDocument::parseText("{\n  \"a\": [1,\n   1e400]\n}", "big.json"); });
  CHECK(msg == "big.json:3:4: invalid JSON: the number 1e400 is beyond the range of a double (about 1.8e308)");
  // The same characters in a string before it are not the number.
  CHECK(errorOf([] { JsonDocument::parseText("{\"note\": \"x 1e400\",\n \"n\": 1e400}", "big.json"); })
            .rfind("big.json:2:7: invalid JSON: the number 1e400", 0) == 0);
  bool input = false;
  try {
    JsonDocument::parseText("-2e999", "big.json");
  } catch (const Error& e) {
    input = e.isInputError();
  }
  CHECK(input);
}

TEST_CASE("ranges and enums say what they accept") {
  auto doc = JsonDocument::parseText("{\"n\": 5, \"k\": \"blue\", \"i\": 2.5}", "r.json");
  REQUIRE(errorOf([&] { doc->root()["n"].asNumber(0, 1); }) ==
          "r.json:1:7: n: expected a number from 0 to 1, found 5");
  REQUIRE(errorOf([&] { doc->root()["k"].asEnum({"red", "green"}); }) ==
          "r.json:1:15: k: expected one of 'red', 'green', found 'blue'");
  REQUIRE(errorOf([&] { doc->root()["i"].asInt(0, 9); }) ==
          "r.json:1:28: i: expected a whole number, found 2.5");
}

TEST_CASE("unknown members are rejected with the allowed list") {
  auto doc = JsonDocument::parseText("{\"a\": 1, \"colour\": 2}", "u.json");
  REQUIRE(errorOf([&] { doc->root().allowOnly({"a", "color"}); }) ==
          "u.json:1:20: colour: unknown field 'colour'; expected one of: a, color");
}

TEST_CASE("escaped keys and unicode keep locations right") {
  auto doc = JsonDocument::parseText("{\"a/b\": \"\\u00e9t\\u00e9\", \"c\": 1}", "x.json");
  REQUIRE(doc->root()["c"].loc().toString() == "x.json:1:31");
  REQUIRE(doc->root()["a/b"].asString() == "\xc3\xa9t\xc3\xa9");
}
