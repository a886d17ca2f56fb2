#pragma once
// A data contract's JSON fields, listed once beside its type and read by every direction:
// writing (to_json), reading (from_json), and any other reader that walks the same list.
//
//   struct Phoneme { std::string symbol; double start = 0, end = 0; };
//   constexpr auto jsonFields(const Phoneme*) {
//     return std::tuple{jsonField("symbol", &Phoneme::symbol), jsonField("start", &Phoneme::start),
//                       jsonField("end", &Phoneme::end)};
//   }
//
// That is all a type needs: nlohmann-json then converts it both ways (Json(phoneme),
// j.get<Phoneme>()), as a member of other contracts too. The list is found by
// argument-dependent lookup, so it lives in the type's own namespace, in its header.
//
// The list must name every member: a member added to the struct but not to its list is a
// compile error (the list's length is checked against the aggregate's member count), so a
// file written from the struct can never silently leave a field out.
//
// Kinds of entry:
//   jsonField(key, &T::m)                     written always; absent when read: m keeps its default
//   jsonField(key, &T::m, JsonRule::Required) absent when read: an error (nlohmann out_of_range)
//   jsonField(key, &T::m, JsonRule::OmitEmpty) not written when m.empty()
//   jsonFieldIf(key, &T::m, predicate)        written only when predicate(object) holds
//   jsonBase<B>()                             the public base B's fields, at the same level
//
// The output is what nlohmann writes for an object: keys sorted, so the order of the list
// does not matter. Readers that want located errors (core/json_document.h) walk the same
// list with forEachJsonField and read each member from a JsonNode.
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/json_optional.h"

namespace animconv {

using Json = nlohmann::json;

enum class JsonRule { Default, Required, OmitEmpty };

template <typename T, typename M>
struct JsonField {
  using Object = T;
  using Member = M;
  const char* key;
  M T::*member;
  JsonRule rule = JsonRule::Default;
  bool (*writtenIf)(const T&) = nullptr;  // null: always (within the rule)

  const M& of(const T& object) const { return object.*member; }
  M& of(T& object) const { return object.*member; }
};

// The fields of a public base class, read and written as if they were the derived type's.
template <typename Base>
struct JsonBase {
  using Type = Base;
};

template <typename T, typename M>
constexpr JsonField<T, M> jsonField(const char* key, M T::*member, JsonRule rule = JsonRule::Default) {
  return {key, member, rule, nullptr};
}

template <typename T, typename M>
constexpr JsonField<T, M> jsonFieldIf(const char* key, M T::*member,
                                      std::type_identity_t<bool (*)(const T&)> writtenIf) {
  return {key, member, JsonRule::Default, writtenIf};
}

template <typename Base>
constexpr JsonBase<Base> jsonBase() {
  return {};
}

// A type with a field list (found by argument-dependent lookup).
template <typename T>
concept JsonContract = requires(const T* tag) { jsonFields(tag); };

template <JsonContract T>
constexpr auto jsonFieldsOf() {
  return jsonFields(static_cast<const T*>(nullptr));
}

namespace json_fields_detail {

// Converts to any member type; only ever named in unevaluated brace-initialisation.
struct AnyMember {
  template <typename M>
  operator M() const;
};

template <typename T, size_t... I>
constexpr bool initializableWith(std::index_sequence<I...>) {
  return requires { T{((void)I, AnyMember{})...}; };
}

// How many members (and bases) brace-initialise the aggregate T.
template <typename T, size_t N = 0>
constexpr size_t aggregateSize() {
  if constexpr (N > 64) return N;
  else if constexpr (initializableWith<T>(std::make_index_sequence<N + 1>{})) return aggregateSize<T, N + 1>();
  else return N;
}

template <typename Entry>
struct IsBase : std::false_type {};
template <typename B>
struct IsBase<JsonBase<B>> : std::true_type {};

template <typename M>
bool isEmpty(const M& value) {
  if constexpr (requires { value.empty(); }) return value.empty();
  else return false;
}

}  // namespace json_fields_detail

// Calls visit(field) for every field of T, with the fields of its bases first, in list order.
template <JsonContract T, typename Visit>
constexpr void forEachJsonField(Visit&& visit) {
  constexpr auto fields = jsonFieldsOf<T>();
  static_assert(std::tuple_size_v<decltype(fields)> == json_fields_detail::aggregateSize<T>(),
                "jsonFields must list every member (and base) of the type");
  std::apply(
      [&](const auto&... entry) {
        (
            [&](const auto& e) {
              using Entry = std::decay_t<decltype(e)>;
              if constexpr (json_fields_detail::IsBase<Entry>::value) forEachJsonField<typename Entry::Type>(visit);
              else visit(e);
            }(entry),
            ...);
      },
      fields);
}

// Adds v's fields to the object j.
template <JsonContract T>
void writeJsonFields(Json& j, const T& v) {
  forEachJsonField<T>([&](const auto& field) {
    const auto& value = field.of(v);
    if (field.rule == JsonRule::OmitEmpty && json_fields_detail::isEmpty(value)) return;
    if (field.writtenIf && !field.writtenIf(v)) return;
    j[field.key] = value;
  });
}

// Reads v's fields from the object j; a member whose key is absent keeps its value unless
// the field is Required. Throws nlohmann's exceptions (readContract in core/json_io.h names
// the file).
template <JsonContract T>
void readJsonFields(const Json& j, T& v) {
  const auto& object = j.template get_ref<const Json::object_t&>();  // type_error unless an object
  forEachJsonField<T>([&](const auto& field) {
    auto it = object.find(field.key);
    if (it != object.end()) it->second.get_to(field.of(v));
    else if (field.rule == JsonRule::Required) (void)j.at(field.key);  // throws: key not found
  });
}

}  // namespace animconv

// Every JsonContract converts to and from JSON through its field list.
namespace nlohmann {
template <animconv::JsonContract T>
struct adl_serializer<T, void> {
  static void to_json(json& j, const T& v) {
    j = json::object();
    animconv::writeJsonFields(j, v);
  }
  static void from_json(const json& j, T& v) { animconv::readJsonFields(j, v); }
};
}  // namespace nlohmann
