#pragma once
// std::optional as JSON: absent or null <-> nullopt. nlohmann-json 3.11 has no built-in
// support; the data contracts use optionals for "no accent", "no concept", ...
#include <optional>

#include <nlohmann/json.hpp>

namespace nlohmann {
template <typename T>
struct adl_serializer<std::optional<T>> {
  static void to_json(json& j, const std::optional<T>& v) {
    if (v) j = *v;
    else j = nullptr;
  }
  static void from_json(const json& j, std::optional<T>& v) {
    if (j.is_null()) v = std::nullopt;
    else v = j.get<T>();
  }
};
}  // namespace nlohmann
