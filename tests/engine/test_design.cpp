// Design document: defaults (METHOD.md section 8), JSON round trip, validation messages.
#include "exo/design.hpp"
#include "exo/error.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <random>

using namespace exo;

namespace {

/// Expects InputError whose field is exactly `field` and whose message contains `words`.
void expectFieldError(const std::function<void()>& f, const std::string& field,
                      const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().field, field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(e.where().file, "test.json") << e.what();
  }
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

}  // namespace

TEST(Design, DefaultsFollowMethodSection8) {
  const Design d = defaultDesign();
  ASSERT_EQ(d.subsystems.size(), 6u);
  validateDesign(d);
  const CableSubsystem& hip =
      d.subsystems[static_cast<std::size_t>(d.find(Joint::Hip, Side::Right))];
  EXPECT_TRUE(hip.via.empty());
  EXPECT_EQ(hip.anchor.segment, PointSegment::Thigh);
  EXPECT_DOUBLE_EQ(hip.anchor.c, 0.6);
  EXPECT_DOUBLE_EQ(hip.anchor.ap, -0.08);
  EXPECT_DOUBLE_EQ(hip.assistance, 0.30);
  EXPECT_DOUBLE_EQ(hip.actuator.pulleyRadius, 0.0126);
  EXPECT_DOUBLE_EQ(hip.actuator.gearRatio, 33);
  EXPECT_DOUBLE_EQ(hip.actuator.efficiency, 0.9);
  EXPECT_DOUBLE_EQ(hip.actuator.continuousTorque, 0.0956);
  EXPECT_DOUBLE_EQ(hip.exit.backpackLength, 0.32);
  EXPECT_DOUBLE_EQ(hip.exit.t1, 0);
  EXPECT_DOUBLE_EQ(hip.cableStiffness, 6e5);
  EXPECT_DOUBLE_EQ(hip.body.a, 8899.7);
  EXPECT_DOUBLE_EQ(hip.body.b, 99.546);
  EXPECT_TRUE(hip.smoothDemand);
  EXPECT_DOUBLE_EQ(hip.smoothingCutoff, 10);
  const CableSubsystem& knee =
      d.subsystems[static_cast<std::size_t>(d.find(Joint::Knee, Side::Left))];
  ASSERT_EQ(knee.via.size(), 1u);
  EXPECT_DOUBLE_EQ(knee.via[0].c, 0.8);
  EXPECT_DOUBLE_EQ(knee.via[0].ap, -0.06);
  EXPECT_EQ(knee.anchor.segment, PointSegment::Shank);
  EXPECT_DOUBLE_EQ(knee.anchor.c, 0.3);
  EXPECT_DOUBLE_EQ(knee.anchor.ap, -0.07);
  const CableSubsystem& ankle =
      d.subsystems[static_cast<std::size_t>(d.find(Joint::Ankle, Side::Left))];
  ASSERT_EQ(ankle.via.size(), 2u);
  EXPECT_EQ(ankle.via[0].segment, PointSegment::Thigh);
  EXPECT_DOUBLE_EQ(ankle.via[0].c, 0.8);
  EXPECT_EQ(ankle.via[1].segment, PointSegment::Shank);
  EXPECT_DOUBLE_EQ(ankle.via[1].c, 0.3);
  EXPECT_EQ(ankle.anchor.segment, PointSegment::Heel);
  EXPECT_DOUBLE_EQ(ankle.assistance, 0.15);
  EXPECT_DOUBLE_EQ(ankle.actuator.pulleyRadius, 0.019);
  EXPECT_DOUBLE_EQ(ankle.actuator.gearRatio, 79);
}

TEST(Design, JsonRoundTripIsExact) {
  Design d = defaultDesign();
  // Awkward doubles: not representable in short decimal form.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  d.subsystems[0].anchor.c = u(rng);
  d.subsystems[0].anchor.ap = -u(rng) * 0.1;
  d.subsystems[1].anchor.ml = 1.0 / 3.0 * 0.01;
  d.subsystems[2].via[0].c = 0.1 + 0.2;
  d.subsystems[3].windows = {{12.5, 61.25}, {90, 5}};
  d.subsystems[4].cableStiffness = 6e6;
  d.subsystems[4].body.enabled = false;
  d.subsystems[5].enabled = false;
  d.subsystems[5].smoothDemand = false;
  d.subsystems[5].actuator.maxSpeed = std::nextafter(1000.0, 2000.0);
  d.reference = ExtensionReference::Common;
  d.name = "täst \"quoted\"";
  const std::string js = toJson(d);
  const Design back = designFromJson(js, "test.json");
  EXPECT_TRUE(back == d);
  EXPECT_EQ(toJson(back), js);
  // File helpers too.
  const std::string path = ::testing::TempDir() + "/design_roundtrip.json";
  saveDesign(d, path);
  EXPECT_TRUE(loadDesign(path) == d);
  std::remove(path.c_str());
}

TEST(Design, MinimalDocumentTakesDocumentedDefaults) {
  const Design d = designFromJson(R"({"schemaVersion": 1, "subsystems": [
      {"joint": "hip", "leg": "left", "anchor": {"segment": "thigh", "c": 0.5, "ap": -0.08}}]})",
                                  "test.json");
  ASSERT_EQ(d.subsystems.size(), 1u);
  EXPECT_EQ(d.subsystems[0].name, "hip L");
  EXPECT_EQ(d.subsystems[0].side, Side::Left);
  EXPECT_DOUBLE_EQ(d.subsystems[0].anchor.ml, 0);
  EXPECT_EQ(d.subsystems[0].windows.size(), 1u);
}

TEST(Design, EachInvalidFieldGetsItsOwnError) {
  const std::string base = toJson(defaultDesign());
  auto load = [](const std::string& s) { return [s] { designFromJson(s, "test.json"); }; };
  // fraction outside [0, 1]
  expectFieldError(load(replaceOnce(base, "\"c\": 0.6", "\"c\": 1.2")), "subsystems[0].anchor.c",
                   "[0, 1]");
  expectFieldError(load(replaceOnce(base, "\"c\": 0.8", "\"c\": -0.1")), "subsystems[2].via[0].c",
                   "[0, 1]");
  // negative radius
  expectFieldError(load(replaceOnce(base, "\"pulleyRadius\": 0.0126", "\"pulleyRadius\": -0.01")),
                   "subsystems[0].actuator.pulleyRadius", "radius must be > 0");
  // ratio ≤ 0
  expectFieldError(load(replaceOnce(base, "\"gearRatio\": 33.0", "\"gearRatio\": 0")),
                   "subsystems[0].actuator.gearRatio", "gear ratio must be > 0");
  // efficiency
  expectFieldError(load(replaceOnce(base, "\"efficiency\": 0.9", "\"efficiency\": 1.5")),
                   "subsystems[0].actuator.efficiency", "(0, 1]");
  // assistance
  expectFieldError(load(replaceOnce(base, "\"assistance\": 0.3", "\"assistance\": -0.3")),
                   "subsystems[0].assistance", "[0, 1]");
  // stiffness
  expectFieldError(load(replaceOnce(base, "\"cableStiffness\": 600000.0", "\"cableStiffness\": 0")),
                   "subsystems[0].cableStiffness", "> 0");
  // wrong type, unknown field, unknown enum value, missing field
  expectFieldError(load(replaceOnce(base, "\"t1\": 0.0", "\"t1\": \"zero\"")),
                   "subsystems[0].exit.t1", "must be a number");
  expectFieldError(load(replaceOnce(base, "\"assistance\": 0.3", "\"asistance\": 0.3")),
                   "subsystems[0].asistance", "unknown field");
  expectFieldError(load(replaceOnce(base, "\"segment\": \"thigh\"", "\"segment\": \"pelvis\"")),
                   "subsystems[0].anchor.segment", "unknown value 'pelvis'");
  expectFieldError(
      load(R"({"schemaVersion": 1, "subsystems": [{"joint": "hip", "leg": "right"}]})"),
      "subsystems[0].anchor", "missing required field");
  // anchor proximal to the joint
  expectFieldError(
      load(replaceOnce(base, "\"segment\": \"shank\"", "\"segment\": \"thigh\"")),  // knee R anchor
      "subsystems[2].anchor.segment", "anchored distal to the knee");
  // duplicate joint/leg
  expectFieldError(load(replaceOnce(base, "\"leg\": \"left\"", "\"leg\": \"right\"")),
                   "subsystems[1].joint", "a second right hip");
}

TEST(Design, ZeroLengthCableSegmentIsRefused) {
  Design d = defaultDesign();
  const int k = d.find(Joint::Ankle, Side::Right);
  d.subsystems[static_cast<std::size_t>(k)].via[1] =
      d.subsystems[static_cast<std::size_t>(k)].via[0];
  expectFieldError([&] { validateDesign(d, "test.json"); },
                   "subsystems[" + std::to_string(k) + "].via[1]", "zero-length cable segment");
  Design e = defaultDesign();
  auto& knee = e.subsystems[static_cast<std::size_t>(e.find(Joint::Knee, Side::Left))];
  knee.via = {knee.anchor};
  expectFieldError([&] { validateDesign(e, "test.json"); },
                   "subsystems[" + std::to_string(e.find(Joint::Knee, Side::Left)) + "].anchor",
                   "zero-length cable segment");
}

TEST(Design, UnknownSchemaVersionIsRefusedWithoutTouchingTheDesign) {
  Design loaded = defaultDesign();
  loaded.subsystems[0].anchor.c = 0.55;
  const Design before = loaded;
  std::string js =
      replaceOnce(toJson(defaultDesign()), "\"schemaVersion\": 1", "\"schemaVersion\": 2");
  expectFieldError([&] { loaded = designFromJson(js, "test.json"); }, "schemaVersion",
                   "unsupported design schema version 2");
  EXPECT_TRUE(loaded == before);
  expectFieldError([&] { loaded = designFromJson(R"({"subsystems": []})", "test.json"); },
                   "schemaVersion", "missing required field");
  EXPECT_TRUE(loaded == before);
}

TEST(Design, MalformedJsonNamesLineAndOffset) {
  try {
    designFromJson("{\n  \"schemaVersion\": 1,\n  \"subsystems\": [,]\n}", "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.json");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_GT(e.where().offset, 0);
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
}
