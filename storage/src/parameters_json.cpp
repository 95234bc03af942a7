#include "hexforge/storage/parameters_json.hpp"

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexforge::storage {

namespace {

using nlohmann::json;

// First pass over the text, for what the DOM no longer tells: the spelling of numbers
// (an integer too large for 64 bits silently becomes a double in the DOM), duplicate
// keys (the DOM keeps the last), and nesting deeper than the format has (so hostile
// input never builds a deep tree).
class Screen final : public nlohmann::json_sax<json> {
 public:
  Screen(std::string what, std::size_t maxDepth) : what_(std::move(what)), maxDepth_(maxDepth) {}
  const std::string& error() const { return error_; }

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t& text) override {
    if (text.find_first_of(".eE") == std::string::npos) return fail("integer " + text + " does not fit in 64 bits");
    return true;
  }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    keys_.emplace_back();
    return enter();
  }
  bool key(string_t& k) override {
    if (!keys_.back().insert(k).second) return fail("key \"" + k + "\" appears twice");
    return true;
  }
  bool end_object() override {
    keys_.pop_back();
    --depth_;
    return true;
  }
  bool start_array(std::size_t) override {
    keys_.emplace_back();  // keeps keys_ aligned with the nesting
    return enter();
  }
  bool end_array() override {
    keys_.pop_back();
    --depth_;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    // nlohmann's messages start with "[json.exception.parse_error.101] parse error at ...".
    std::string text = e.what();
    if (const auto p = text.find("] "); p != std::string::npos) text = text.substr(p + 2);
    return fail(text);
  }

 private:
  bool enter() {
    if (++depth_ > maxDepth_) return fail("nested deeper than " + std::to_string(maxDepth_) + " levels");
    return true;
  }
  bool fail(std::string problem) {
    if (error_.empty()) error_ = what_ + ": " + std::move(problem);
    return false;
  }

  std::string what_;
  std::size_t maxDepth_;
  std::size_t depth_ = 0;
  std::vector<std::set<std::string>> keys_;
  std::string error_;
};

json parseScreened(std::string_view text, const std::string& what, std::size_t maxDepth) {
  Screen screen(what, maxDepth);
  if (!json::sax_parse(text, &screen)) throw JsonError(screen.error().empty() ? what + ": invalid JSON" : screen.error());
  return json::parse(text);
}

const char* typeName(const json& j) {
  if (j.is_number_integer()) return "an integer";
  if (j.is_number_float()) return "a number";
  return j.type_name();  // "null", "boolean", "string", "array", "object"
}

[[noreturn]] void fail(const std::string& what, const std::string& problem) { throw JsonError(what + ": " + problem); }

// An element id: a non-negative integer below kNone (the "no element" marker).
std::uint32_t elementId(const json& j, const std::string& where) {
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v >= kernel::kNone)
      fail(where, std::to_string(v) + " is not an element id (ids are below " + std::to_string(kernel::kNone) + ")");
    return std::uint32_t(v);
  }
  if (j.is_number_integer()) fail(where, "negative id " + std::to_string(j.get<std::int64_t>()));
  fail(where, std::string("expected an element id, got ") + typeName(j));
}

const json& pairAt(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2) fail(where, "expected a pair [a, b]");
  return j;
}

}  // namespace

kernel::Parameters parametersFromJson(std::string_view text) {
  const std::string what = "parameters JSON";
  // Depth 2: a Vec3 is an array of three numbers inside the object.
  const json j = parseScreened(text, what, 2);
  if (!j.is_object()) fail(what, std::string("expected an object, got ") + typeName(j));
  kernel::Parameters params;
  for (const auto& [key, value] : j.items()) {
    const std::string where = what + ": \"" + key + "\"";
    if (value.is_boolean()) {
      params.emplace(key, value.get<bool>());
    } else if (value.is_number_unsigned()) {
      const auto v = value.get<std::uint64_t>();
      if (v > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
        fail(where, "integer " + std::to_string(v) + " does not fit in 64 bits");
      params.emplace(key, std::int64_t(v));
    } else if (value.is_number_integer()) {
      params.emplace(key, value.get<std::int64_t>());
    } else if (value.is_number_float()) {
      params.emplace(key, value.get<double>());
    } else if (value.is_string()) {
      params.emplace(key, value.get<std::string>());
    } else if (value.is_array()) {
      if (value.size() != 3) fail(where, "a vector has 3 components, this array has " + std::to_string(value.size()));
      kernel::Vec3 v;
      for (int k = 0; k < 3; ++k) {
        if (!value[k].is_number()) fail(where, std::string("a vector's components are numbers, got ") + typeName(value[k]));
        v[k] = value[k].get<double>();
      }
      params.emplace(key, v);
    } else {
      fail(where, std::string("expected a boolean, number, string or vector, got ") + typeName(value));
    }
  }
  return params;
}

kernel::Selection selectionFromJson(std::string_view text) {
  const std::string what = "selection JSON";
  const json j = parseScreened(text, what, 3);
  if (!j.is_object()) fail(what, std::string("expected an object, got ") + typeName(j));
  kernel::Selection s;
  for (const auto& [key, value] : j.items()) {
    const std::string where = what + ": \"" + key + "\"";
    if (key != "hexes" && key != "faces" && key != "edges" && key != "vertices")
      fail(what, "unknown key \"" + key + "\" (expected hexes, faces, edges, vertices)");
    if (!value.is_array()) fail(where, std::string("expected an array, got ") + typeName(value));
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      const json& item = value[i];
      if (key == "hexes") {
        s.hexes.push_back(elementId(item, at));
      } else if (key == "vertices") {
        s.vertices.push_back(elementId(item, at));
      } else if (key == "faces") {
        const json& p = pairAt(item, at);
        const std::uint32_t hex = elementId(p[0], at);
        if (!p[1].is_number_integer() || p[1].get<std::int64_t>() < 0 || p[1].get<std::int64_t>() > 5)
          fail(at, "face index must be an integer 0..5, got " + p[1].dump());
        s.faces.push_back({hex, std::uint8_t(p[1].get<std::int64_t>())});
      } else {
        const json& p = pairAt(item, at);
        s.edges.emplace_back(elementId(p[0], at), elementId(p[1], at));
      }
    }
  }
  return s;
}

}  // namespace hexforge::storage
