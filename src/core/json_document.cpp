#include "core/json_document.h"

#include <algorithm>
#include <cctype>

#include "core/atomic_file.h"

namespace animconv {

namespace {

// Converts a byte offset into a 1-based line and column.
std::pair<int, int> lineColumn(const std::string& text, size_t offset) {
  int line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The first character of the token that ends at `end` (a string literal or a bare word).
size_t tokenStart(const std::string& text, size_t end) {
  if (end >= text.size()) return end;
  if (text[end] == '"') {
    size_t i = end;
    while (i > 0) {
      --i;
      if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) return i;
    }
    return end;
  }
  size_t i = end;
  while (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) ||
                   std::string_view("+-.").find(text[i - 1]) != std::string_view::npos))
    --i;
  return i;
}

// Where the number token `number` first stands in JSON text: outside string literals and
// whole (not the tail of a longer number). npos when it does not.
size_t numberTokenAt(const std::string& text, const std::string& number) {
  const auto partOfNumber = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || std::string_view("+-.eE").find(c) != std::string_view::npos;
  };
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (inString) {
      if (text[i] == '\\') ++i;
      else if (text[i] == '"') inString = false;
    } else if (text[i] == '"') {
      inString = true;
    } else if (text.compare(i, number.size(), number) == 0 && (i == 0 || !partOfNumber(text[i - 1])) &&
               (i + number.size() == text.size() || !partOfNumber(text[i + number.size()]))) {
      return i;
    }
  }
  return std::string::npos;
}

std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Walks valid JSON text and records where each value starts, keyed by JSON pointer.
class Locator {
 public:
  Locator(const std::string& text, const std::string& fileName, std::map<std::string, std::pair<int, int>>& out)
      : text_(text), fileName_(fileName), out_(out) {}

  void run() {
    skipSpace();
    value("");
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        col_ = 1;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++col_;
        ++pos_;
      } else {
        break;
      }
    }
  }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else if ((static_cast<unsigned char>(text_[pos_]) & 0xC0) != 0x80) {
      ++col_;  // count characters, not UTF-8 continuation bytes
    }
    ++pos_;
  }
  std::string string() {
    std::string s;
    advance();  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') {
        advance();
        s += text_[pos_] == 'n' ? '\n' : text_[pos_];
        if (text_[pos_] == 'u') {  // \uXXXX: only its location matters here
          for (int i = 0; i < 4; ++i) advance();
        }
      } else {
        s += text_[pos_];
      }
      advance();
    }
    advance();  // closing quote
    return s;
  }
  void value(const std::string& pointer, int depth = 0) {
    if (depth > JsonDocument::kMaxDepth)
      throw Error(FileLoc{fileName_, line_, col_}, "",
                  "values nested more than " + std::to_string(JsonDocument::kMaxDepth) + " deep");
    out_[pointer] = {line_, col_};
    char c = text_[pos_];
    if (c == '{') {
      advance();
      skipSpace();
      if (text_[pos_] == '}') {
        advance();
        return;
      }
      while (true) {
        skipSpace();
        std::string key = string();
        skipSpace();
        advance();  // ':'
        skipSpace();
        value(pointer + "/" + escapePointerToken(key), depth + 1);
        skipSpace();
        if (text_[pos_] == ',') {
          advance();
          continue;
        }
        advance();  // '}'
        return;
      }
    } else if (c == '[') {
      advance();
      skipSpace();
      if (text_[pos_] == ']') {
        advance();
        return;
      }
      for (size_t i = 0;; ++i) {
        skipSpace();
        value(pointer + "/" + std::to_string(i), depth + 1);
        skipSpace();
        if (text_[pos_] == ',') {
          advance();
          continue;
        }
        advance();  // ']'
        return;
      }
    } else if (c == '"') {
      string();
    } else {
      while (pos_ < text_.size() && std::string_view(",]} \t\r\n").find(text_[pos_]) ==
                                        std::string_view::npos)
        advance();
    }
  }

  const std::string& text_;
  const std::string& fileName_;
  std::map<std::string, std::pair<int, int>>& out_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

static std::string formatNumber(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string describeJsonType(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "a value";
  }
}

std::shared_ptr<const JsonDocument> JsonDocument::parseFile(const std::filesystem::path& path) {
  return parseText(readFile(path), path.string());
}

std::shared_ptr<const JsonDocument> JsonDocument::parseText(std::string text, std::string fileName) {
  auto doc = std::shared_ptr<JsonDocument>(new JsonDocument());
  doc->fileName_ = std::move(fileName);
  try {
    doc->json_ = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte is one past the last character of the token that broke the parse; point at
    // the token's first character, as an editor would.
    auto [line, col] = lineColumn(text, tokenStart(text, e.byte > 0 ? e.byte - 1 : 0));
    std::string what = e.what();
    auto colon = what.find("syntax error");
    if (colon != std::string::npos) what = what.substr(colon);
    throw Error(FileLoc{doc->fileName_, line, col}, "", "invalid JSON: " + what);
  } catch (const Json::out_of_range& e) {
    // A number beyond a double's range ("1e400"): the library names the number but not where
    // it is. It stops at the first such number, so the first token that spells it is the one.
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = number.empty() ? std::string::npos : numberTokenAt(text, number);
    auto [line, col] = at == std::string::npos ? std::pair<int, int>{0, 0} : lineColumn(text, at);
    throw Error(FileLoc{doc->fileName_, line, col}, "",
                "invalid JSON: the number " + number + " is beyond the range of a double (about 1.8e308)");
  }
  Locator(text, doc->fileName_, doc->locations_).run();
  return doc;
}

JsonNode JsonDocument::root() const { return JsonNode(this, &json_, "", ""); }

JsonNode JsonDocument::nodeAt(const std::string& pointer) const {
  JsonNode node = root();
  size_t at = 0;
  while (at < pointer.size() && pointer[at] == '/') {
    const size_t end = std::min(pointer.find('/', at + 1), pointer.size());
    std::string token = pointer.substr(at + 1, end - at - 1);
    for (size_t i; (i = token.find("~1")) != std::string::npos;) token.replace(i, 2, "/");
    for (size_t i; (i = token.find("~0")) != std::string::npos;) token.replace(i, 2, "~");
    if (node.isObject() && node.has(token)) {
      node = node[token];
    } else if (node.isArray() && !token.empty() && token.find_first_not_of("0123456789") == std::string::npos &&
               token.size() < 10 && std::stoul(token) < node.size()) {
      node = node.at(std::stoul(token));
    } else {
      break;
    }
    at = end;
  }
  return node;
}

FileLoc JsonDocument::locate(const std::string& pointer) const {
  auto it = locations_.find(pointer);
  if (it == locations_.end()) return FileLoc{fileName_, 0, 0};
  return FileLoc{fileName_, it->second.first, it->second.second};
}

JsonNode::JsonNode(const JsonDocument* doc, const Json* value, std::string pointer, std::string path)
    : doc_(doc), value_(value), pointer_(std::move(pointer)), path_(std::move(path)) {}

void JsonNode::fail(const std::string& message) const { throw Error(loc(), path_, message); }

void JsonPlace::fail(const std::string& message) const { throw Error(loc, path, message); }

static std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

bool JsonNode::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::operator[](const std::string& key) const {
  if (!value_->is_object()) fail("expected an object, found " + describeJsonType(*value_));
  auto it = value_->find(key);
  if (it == value_->end()) fail("missing required field '" + key + "'");
  return JsonNode(doc_, &*it, pointer_ + "/" + escapePointerToken(key), childPath(path_, key));
}

std::optional<JsonNode> JsonNode::find(const std::string& key) const {
  if (!value_->is_object()) fail("expected an object, found " + describeJsonType(*value_));
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonNode(doc_, &*it, pointer_ + "/" + escapePointerToken(key), childPath(path_, key));
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  if (!value_->is_object()) fail("expected an object, found " + describeJsonType(*value_));
  std::vector<std::pair<std::string, JsonNode>> out;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    out.emplace_back(it.key(), JsonNode(doc_, &it.value(),
                                        pointer_ + "/" + escapePointerToken(it.key()),
                                        childPath(path_, it.key())));
  return out;
}

void JsonNode::allowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& [key, node] : members()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    node.fail("unknown field '" + key + "'; expected one of: " + list);
  }
}

size_t JsonNode::size() const {
  if (!value_->is_array()) fail("expected an array, found " + describeJsonType(*value_));
  return value_->size();
}

JsonNode JsonNode::at(size_t i) const {
  if (!value_->is_array()) fail("expected an array, found " + describeJsonType(*value_));
  if (i >= value_->size()) fail("expected at least " + std::to_string(i + 1) + " elements");
  return JsonNode(doc_, &(*value_)[i], pointer_ + "/" + std::to_string(i),
                  path_ + "[" + std::to_string(i) + "]");
}

std::vector<JsonNode> JsonNode::items() const {
  std::vector<JsonNode> out;
  for (size_t i = 0; i < size(); ++i) out.push_back(at(i));
  return out;
}

std::string JsonNode::asString() const {
  if (!value_->is_string()) fail("expected a string, found " + describeJsonType(*value_));
  return value_->get<std::string>();
}

std::string JsonNode::asNonEmptyString() const {
  std::string s = asString();
  if (s.empty()) fail("expected a non-empty string");
  return s;
}

std::string JsonNode::asEnum(const std::vector<std::string>& allowed) const {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("'" + a + "'");
  if (!value_->is_string()) fail("expected one of " + list + ", found " + describeJsonType(*value_));
  std::string s = value_->get<std::string>();
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    fail("expected one of " + list + ", found '" + s + "'");
  return s;
}

double JsonNode::asNumber() const {
  if (!value_->is_number()) fail("expected a number, found " + describeJsonType(*value_));
  return value_->get<double>();
}

double JsonNode::asNumber(double lo, double hi) const {
  double v = asNumber();
  if (v < lo || v > hi)
    fail("expected a number from " + formatNumber(lo) + " to " + formatNumber(hi) + ", found " +
         formatNumber(v));
  return v;
}

int64_t JsonNode::asInt(int64_t lo, int64_t hi) const {
  if (!value_->is_number_integer())
    fail("expected a whole number, found " +
         (value_->is_number() ? formatNumber(value_->get<double>()) : describeJsonType(*value_)));
  int64_t v = value_->get<int64_t>();
  if (v < lo || v > hi)
    fail("expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
         ", found " + std::to_string(v));
  return v;
}

bool JsonNode::asBool() const {
  if (!value_->is_boolean()) fail("expected true or false, found " + describeJsonType(*value_));
  return value_->get<bool>();
}

std::string JsonNode::get(const std::string& key, const std::string& fallback) const {
  auto n = find(key);
  return n ? n->asString() : fallback;
}
double JsonNode::get(const std::string& key, double fallback, double lo, double hi) const {
  auto n = find(key);
  return n ? n->asNumber(lo, hi) : fallback;
}
int64_t JsonNode::getInt(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) const {
  auto n = find(key);
  return n ? n->asInt(lo, hi) : fallback;
}
bool JsonNode::getBool(const std::string& key, bool fallback) const {
  auto n = find(key);
  return n ? n->asBool() : fallback;
}

}  // namespace animconv
