#pragma once
// A data contract read strictly from a located JSON value (core/json_document.h) through its
// field list (core/json_fields.h), so that a hand-edited or damaged stage file is one clear
// error, "render/bank/speech.json:40:17: turns[1].phrases: missing required field 'words'",
// and never a stage that runs on with part of its input gone:
// - every field the writer always writes must be there (a field it may leave out, OmitEmpty
//   or written only under a condition, keeps its default when absent);
// - no other key may be;
// - every value must have its member's type: numbers finite and, for integers, whole and in
//   range; arrays of a fixed length that length.
// Ranges, vocabularies and cross-references are the contract's own: its reader checks them on
// the result, with the same JsonNode for the location.
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/json_document.h"
#include "core/json_fields.h"

namespace animconv {

template <JsonContract T>
void readStrict(const JsonNode& node, T& out);

template <JsonContract T>
T readStrict(const JsonNode& node) {
  T out{};
  readStrict(node, out);
  return out;
}

namespace json_strict_detail {

// Declared first, so each finds the others whatever the nesting.
void read(const JsonNode& n, std::string& v);
void read(const JsonNode& n, bool& v);
void read(const JsonNode& n, double& v);
void read(const JsonNode& n, int& v);
void read(const JsonNode& n, int64_t& v);
template <typename X>
void read(const JsonNode& n, std::optional<X>& v);
template <typename X>
void read(const JsonNode& n, std::vector<X>& v);
template <typename X>
void read(const JsonNode& n, std::map<std::string, X>& v);
template <typename X, size_t N>
void read(const JsonNode& n, std::array<X, N>& v);
template <typename A, typename B>
void read(const JsonNode& n, std::pair<A, B>& v);
template <JsonContract T>
void read(const JsonNode& n, T& v);

inline void read(const JsonNode& n, std::string& v) { v = n.asString(); }
inline void read(const JsonNode& n, bool& v) { v = n.asBool(); }
inline void read(const JsonNode& n, double& v) {
  v = n.asNumber();
  if (!std::isfinite(v)) n.fail("expected a finite number");
}
inline void read(const JsonNode& n, int& v) { v = static_cast<int>(n.asInt(INT_MIN, INT_MAX)); }
inline void read(const JsonNode& n, int64_t& v) { v = n.asInt(INT64_MIN, INT64_MAX); }

template <typename X>
void read(const JsonNode& n, std::optional<X>& v) {
  if (n.isNull()) {
    v.reset();
    return;
  }
  X x{};
  read(n, x);
  v = std::move(x);
}

template <typename X>
void read(const JsonNode& n, std::vector<X>& v) {
  v.clear();
  v.reserve(n.size());
  for (const JsonNode& item : n.items()) {
    X x{};
    read(item, x);
    v.push_back(std::move(x));
  }
}

template <typename X>
void read(const JsonNode& n, std::map<std::string, X>& v) {
  v.clear();
  for (const auto& [key, member] : n.members()) read(member, v[key]);
}

template <typename X, size_t N>
void read(const JsonNode& n, std::array<X, N>& v) {
  if (!n.isArray() || n.size() != N) n.fail("expected an array of " + std::to_string(N) + " values");
  for (size_t i = 0; i < N; ++i) read(n.at(i), v[i]);
}

template <typename A, typename B>
void read(const JsonNode& n, std::pair<A, B>& v) {
  if (!n.isArray() || n.size() != 2) n.fail("expected a pair: an array of 2 values");
  read(n.at(0), v.first);
  read(n.at(1), v.second);
}

template <JsonContract T>
void read(const JsonNode& n, T& v) {
  readStrict(n, v);
}

}  // namespace json_strict_detail

template <JsonContract T>
void readStrict(const JsonNode& node, T& out) {
  if (!node.isObject()) node.fail("expected an object, found " + describeJsonType(node.json()));
  std::vector<std::string> keys;
  forEachJsonField<T>([&](const auto& field) { keys.emplace_back(field.key); });
  node.allowOnly(keys);
  forEachJsonField<T>([&](const auto& field) {
    const std::optional<JsonNode> child = node.find(field.key);
    if (!child) {
      if (field.rule == JsonRule::OmitEmpty || field.writtenIf) return;  // the writer may leave it out
      node.fail(std::string("missing required field '") + field.key + "'");
    }
    json_strict_detail::read(*child, field.of(out));
  });
}

}  // namespace animconv

namespace animconv {

// A name that must be one of the scene's agents ("speaker", "agent"): an Error at `node`.
void requireAgent(const JsonNode& node, const std::string& name, const std::vector<std::string>& agents);

}  // namespace animconv
