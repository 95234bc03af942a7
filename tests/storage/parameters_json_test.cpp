// Parameters and selections read back from the kernel's canonical JSON.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hexforge/storage/parameters_json.hpp"

namespace hexforge::storage::test {
namespace {

using kernel::Parameters;
using kernel::Selection;

std::string errorOf(std::string_view json, bool selection = false) {
  try {
    if (selection) selectionFromJson(json);
    else parametersFromJson(json);
  } catch (const JsonError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParametersJson, KernelOutputRoundTrips) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    Parameters p;
    const int n = int(rng() % 6);
    for (int i = 0; i < n; ++i) {
      std::string key = std::to_string(rng() % 10);
      if (rng() % 2) key.append("é\"\\\n");  // escapes and UTF-8 in keys
      switch (rng() % 4) {
        case 0: p[key] = rng() % 2 == 0; break;
        case 1: p[key] = std::int64_t(rng()) * (rng() % 2 ? -1 : 1) * 1000003; break;
        case 2: p[key] = std::uniform_real_distribution<double>(-1e9, 1e9)(rng) * (rng() % 3 ? 1 : 1e-300); break;
        default: p[key] = std::string(1 + rng() % 5, char(1 + rng() % 126)); break;
      }
    }
    const std::string json = kernel::toJson(p);
    EXPECT_EQ(parametersFromJson(json), p) << json;
  }
}

TEST(ParametersJson, NumbersKeepTheirType) {
  const Parameters p = parametersFromJson(R"({"a":2.0,"b":2,"c":-0.0,"d":1e300,"e":-9223372036854775808,"f":9223372036854775807})");
  EXPECT_EQ(std::get<double>(p.at("a")), 2.0);
  EXPECT_EQ(std::get<std::int64_t>(p.at("b")), 2);
  EXPECT_TRUE(std::signbit(std::get<double>(p.at("c"))));
  EXPECT_EQ(std::get<double>(p.at("d")), 1e300);
  EXPECT_EQ(std::get<std::int64_t>(p.at("e")), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(std::get<std::int64_t>(p.at("f")), std::numeric_limits<std::int64_t>::max());
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::get<double>(parametersFromJson(kernel::toJson(Parameters{{"x", third}})).at("x")), third);
}

TEST(ParametersJson, MalformedParametersAreRefused) {
  EXPECT_EQ(errorOf("[1]"), "parameters JSON: expected an object, got array");
  EXPECT_EQ(errorOf(R"({"a":null})"), "parameters JSON: \"a\": expected a boolean, number, string or vector, got null");
  EXPECT_EQ(errorOf(R"({"a":[1]})"), "parameters JSON: \"a\": a vector has 3 components, this array has 1");
  EXPECT_EQ(errorOf(R"({"a":[1,[2],3]})"), "parameters JSON: nested deeper than 2 levels");
  EXPECT_EQ(errorOf(R"({"a":[1,true,3]})"), "parameters JSON: \"a\": a vector's components are numbers, got boolean");
  EXPECT_EQ(errorOf(R"({"a":9223372036854775808})"), "parameters JSON: \"a\": integer 9223372036854775808 does not fit in 64 bits");
  EXPECT_EQ(errorOf(R"({"a":123456789012345678901234567890})"),
            "parameters JSON: integer 123456789012345678901234567890 does not fit in 64 bits");
  EXPECT_EQ(errorOf(R"({"a":1,"a":2})"), "parameters JSON: key \"a\" appears twice");
  EXPECT_NE(errorOf(R"({"a":1)").find("parameters JSON: "), std::string::npos);
  EXPECT_NE(errorOf("").find("parameters JSON: "), std::string::npos);
  EXPECT_NE(errorOf(R"({"a":1} x)").find("parameters JSON: "), std::string::npos);
  EXPECT_NE(errorOf(std::string(100000, '[')).find("nested deeper"), std::string::npos);
}

TEST(ParametersJson, SelectionsRoundTrip) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    Selection s;
    for (int i = int(rng() % 4); i > 0; --i) s.hexes.push_back(rng());
    for (int i = int(rng() % 4); i > 0; --i) s.faces.push_back({kernel::HexId(rng() % 1000), std::uint8_t(rng() % 6)});
    for (int i = int(rng() % 4); i > 0; --i) s.edges.emplace_back(rng() % 0xFFFFFFFFu, rng() % 77);
    for (int i = int(rng() % 4); i > 0; --i) s.vertices.push_back(rng() % 0xFFFFFFFFu);
    for (auto& h : s.hexes) h %= 0xFFFFFFFFu;
    const std::string json = kernel::toJson(s);
    EXPECT_EQ(selectionFromJson(json), s) << json;
  }
  EXPECT_TRUE(selectionFromJson("{}").empty());
  EXPECT_TRUE(selectionFromJson(R"({"hexes":[]})").empty());
}

TEST(ParametersJson, MalformedSelectionsAreRefused) {
  auto sel = [](std::string_view json) { return errorOf(json, true); };
  EXPECT_EQ(sel(R"({"faces":[[3,6]]})"), "selection JSON: \"faces\"[0]: face index must be an integer 0..5, got 6");
  EXPECT_EQ(sel(R"({"faces":[[3,-1]]})"), "selection JSON: \"faces\"[0]: face index must be an integer 0..5, got -1");
  EXPECT_EQ(sel(R"({"faces":[[3,1.0]]})"), "selection JSON: \"faces\"[0]: face index must be an integer 0..5, got 1.0");
  EXPECT_EQ(sel(R"({"hexes":[1,-2]})"), "selection JSON: \"hexes\"[1]: negative id -2");
  EXPECT_EQ(sel(R"({"vertices":[4294967296]})"),
            "selection JSON: \"vertices\"[0]: 4294967296 is not an element id (ids are below 4294967295)");
  EXPECT_EQ(sel(R"({"vertices":[4294967295]})"),
            "selection JSON: \"vertices\"[0]: 4294967295 is not an element id (ids are below 4294967295)");
  EXPECT_EQ(sel(R"({"hexes":[1.5]})"), "selection JSON: \"hexes\"[0]: expected an element id, got a number");
  EXPECT_EQ(sel(R"({"hexes":["1"]})"), "selection JSON: \"hexes\"[0]: expected an element id, got string");
  EXPECT_EQ(sel(R"({"edges":[[1,2,3]]})"), "selection JSON: \"edges\"[0]: expected a pair [a, b]");
  EXPECT_EQ(sel(R"({"edges":[1]})"), "selection JSON: \"edges\"[0]: expected a pair [a, b]");
  EXPECT_EQ(sel(R"({"hexes":1})"), "selection JSON: \"hexes\": expected an array, got an integer");
  EXPECT_EQ(sel(R"({"cells":[1]})"), "selection JSON: unknown key \"cells\" (expected hexes, faces, edges, vertices)");
  EXPECT_EQ(sel(R"({"faces":[[[1]]]})"), "selection JSON: nested deeper than 3 levels");
  EXPECT_EQ(sel("null"), "selection JSON: expected an object, got null");
}

}  // namespace
}  // namespace hexforge::storage::test
