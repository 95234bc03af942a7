// Vec3 parameters end to end: the command-line/journal words, the declaration's range per
// component, the canonical JSON a project stores, and the words printed back.

#include <gtest/gtest.h>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/operator_arguments.hpp"
#include "hexforge/storage/parameters_json.hpp"
#include "geometry/geometry_operators.hpp"

namespace hexforge::operators::test {
namespace {

using namespace hexforge::kernel;

const OperatorDeclaration& transform() {
  static const Transform t;
  return t.declaration();
}

Vec3 parsedBy(const std::string& word) {
  return std::get<Vec3>(parseOperatorArguments(transform(), {word}).parameters.at("by"));
}

TEST(Vec3Parameters, WordsAreThreeFiniteNumbers) {
  EXPECT_EQ(parsedBy("by=0.1,0,-2"), Vec3(0.1, 0, -2));
  EXPECT_EQ(parsedBy("by=1e-3,2.5,3"), Vec3(1e-3, 2.5, 3));
  for (const char* bad : {"by=1,2", "by=1,2,3,4", "by=1,x,3", "by=1,inf,3", "by=", "by=1,,3", "by=nan,0,0"}) {
    try {
      parseOperatorArguments(transform(), {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find("three finite numbers"), std::string::npos) << bad << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(Vec3Parameters, EachComponentIsCheckedAgainstTheRange) {
  EXPECT_EQ(std::get<Vec3>(completeParameters(transform(), {}).at("factor")), Vec3(1, 1, 1));
  try {
    completeParameters(transform(), {{"by", Vec3(0, 0, 2e6)}});
    ADD_FAILURE() << "out of range accepted";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("its z is above the maximum"), std::string::npos) << e.what();
  }
  EXPECT_THROW(completeParameters(transform(), {{"by", 0.5}}), KernelError);  // a number is not a vector
  EXPECT_THROW(completeParameters(transform(), {{"angle", Vec3(1, 2, 3)}}), KernelError);
}

TEST(Vec3Parameters, JsonIsAnArrayOfThreeNumbersAndRoundTrips) {
  const Parameters p{{"by", Vec3(0.1, -0.0, 3)}, {"angle", 30.0}};
  const std::string json = toJson(p);
  EXPECT_EQ(json, R"({"angle":30.0,"by":[0.1,-0.0,3.0]})");
  const Parameters back = storage::parametersFromJson(json);
  EXPECT_EQ(toJson(back), json);
  EXPECT_TRUE(std::signbit(std::get<Vec3>(back.at("by")).y()));
  EXPECT_EQ(std::get<Vec3>(storage::parametersFromJson(R"({"by":[1,2,3]})").at("by")), Vec3(1, 2, 3));
  for (const char* bad : {R"({"by":[1,2]})", R"({"by":[1,"a",3]})", R"({"by":[[1],2,3]})", R"({"by":[]})"})
    EXPECT_THROW(storage::parametersFromJson(bad), storage::JsonError) << bad;
}

TEST(Vec3Parameters, PrintedWordsLeaveDefaultsOutAndReadBack) {
  const Parameters complete = completeParameters(transform(), {{"by", Vec3(0.1, 0, -0.0)}});
  const auto words = formatOperatorArguments(transform(), complete, {});
  ASSERT_EQ(words.size(), 1u);  // mode, axis, factor … are their defaults
  EXPECT_EQ(words[0], "by=0.1,0.0,-0.0");
  const Parameters again = completeParameters(transform(), parseOperatorArguments(transform(), words).parameters);
  EXPECT_EQ(toJson(again), toJson(complete));
  // -0,0,0 is not the default 0,0,0 bit for bit: it is kept.
  EXPECT_EQ(formatOperatorArguments(transform(), completeParameters(transform(), {{"by", Vec3(-0.0, 0, 0)}}), {}).size(), 1u);
}

}  // namespace
}  // namespace hexforge::operators::test
