// exo::detectTrialEvents: the one-call events stage equals the hand-written chain
// (filterTrial → detectContacts on the raw plates → zeniEvents → combineEvents → findStrides)
// on the ten WBDS trials; marker-set choice and the reasons given when landmarks are missing.
#include "exo/error.hpp"
#include "exo/io.hpp"
#include "exo/trial_events.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

const std::string kData = EXO_SHARED_DATA;
const int kSubjects[] = {27, 28, 29, 31, 33, 34, 35, 37, 41, 42};

exo::Trial wbds(int s) {
  const std::string b = kData + "/wbds/WBDS" + std::to_string(s) + "walkO01C";
  return exo::readWbdsTrial(b + "mkr.txt", b + "grf.txt");
}

TEST(TrialEvents, MatchesTheHandChainOnWbds) {
  int compared = 0;
  for (int s : kSubjects) {
    SCOPED_TRACE("WBDS " + std::to_string(s));
    const exo::Trial raw = wbds(s);
    const exo::TrialEvents ev = exo::detectTrialEvents(raw);
    ASSERT_TRUE(ev.feetFound) << ev.whyNot;
    ASSERT_NE(ev.markerSet, nullptr);
    EXPECT_EQ(ev.markerSet->name, "WBDS");

    // The chain written out with the WBDS labels.
    exo::SignalOptions so;
    so.throwOnLongGap = false;
    const exo::Trial f = exo::filterTrial(raw, so);
    exo::Feet feet;
    for (int k = 0; k < 2; ++k) {
      const std::string p = k == 0 ? "R." : "L.";
      feet[k].heel = f.marker(p + "Heel")->xyz;
      feet[k].toe = 0.5 * (f.marker(p + "MT1")->xyz + f.marker(p + "MT5")->xyz);
    }
    const exo::Track pelvis = 0.5 * (f.marker("R.PSIS")->xyz + f.marker("L.PSIS")->xyz);
    const auto contacts = exo::detectContacts(raw, feet);
    const auto zeni = exo::zeniEvents(feet, pelvis, f.markerRate, f.startTime);
    const exo::EventSet es = exo::combineEvents(contacts, zeni);

    ASSERT_EQ(ev.contacts.size(), contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      EXPECT_EQ(ev.contacts[i].plate, contacts[i].plate);
      EXPECT_EQ(ev.contacts[i].side, contacts[i].side);
      EXPECT_EQ(ev.contacts[i].clean, contacts[i].clean);
      EXPECT_DOUBLE_EQ(ev.contacts[i].start, contacts[i].start);
      EXPECT_DOUBLE_EQ(ev.contacts[i].end, contacts[i].end);
    }
    EXPECT_EQ(ev.zeni.size(), zeni.size());
    ASSERT_EQ(ev.events.events.size(), es.events.size());
    for (std::size_t i = 0; i < es.events.size(); ++i) {
      EXPECT_DOUBLE_EQ(ev.events.events[i].time, es.events[i].time);
      EXPECT_EQ(ev.events.events[i].side, es.events[i].side);
      EXPECT_EQ(ev.events.events[i].kind, es.events[i].kind);
    }
    EXPECT_DOUBLE_EQ(ev.events.icBias, es.icBias);
    for (exo::Side side : {exo::Side::Right, exo::Side::Left}) {
      const auto st = exo::findStrides(es.events, contacts, side);
      const auto& got = ev.strides[static_cast<int>(side)];
      ASSERT_EQ(got.size(), st.size());
      for (std::size_t i = 0; i < st.size(); ++i) {
        EXPECT_DOUBLE_EQ(got[i].start, st[i].start);
        EXPECT_DOUBLE_EQ(got[i].end, st[i].end);
        EXPECT_EQ(got[i].stanceOnPlate, st[i].stanceOnPlate);
      }
      // Walking at 1.2–1.5 m/s: strides last about 1 s (WBDS: 0.9–1.3 s).
      for (const auto& x : got) {
        EXPECT_GT(x.end - x.start, 0.8);
        EXPECT_LT(x.end - x.start, 1.4);
      }
    }
    // Every WBDS trial yields at least one stride.
    EXPECT_FALSE(ev.strides[0].empty() && ev.strides[1].empty());
    ++compared;
  }
  EXPECT_EQ(compared, 10);
}

TEST(TrialEvents, LandmarksUsedAreNamed) {
  const exo::TrialEvents ev = exo::detectTrialEvents(wbds(29));
  ASSERT_TRUE(ev.feetFound);
  ASSERT_EQ(ev.landmarks.used.size(), 5u);
  EXPECT_EQ(ev.landmarks.used[0], "R heel: R.Heel");
  EXPECT_EQ(ev.landmarks.used[1], "R toe: mid(R.MT1, R.MT5)");
  EXPECT_EQ(ev.landmarks.used[4], "pelvis: mid(R.PSIS, L.PSIS)");
  EXPECT_TRUE(ev.landmarks.missing.empty());
}

TEST(TrialEvents, PlugInGaitC3dUsesToeAndSacrum) {
  const exo::TrialEvents ev = exo::detectTrialEvents(exo::loadTrial({kData + "/bmclab/Gait.c3d"}));
  ASSERT_TRUE(ev.feetFound) << ev.whyNot;
  EXPECT_EQ(ev.markerSet->name, "PlugInGait");
  ASSERT_EQ(ev.landmarks.used.size(), 5u);
  EXPECT_EQ(ev.landmarks.used[1], "R toe: RTOE");
  EXPECT_EQ(ev.landmarks.used[4], "pelvis: VSAC");
  ASSERT_EQ(ev.contacts.size(), 2u);
  // One contact per foot (FP2 right, FP1 left: the file's own assignment in its events).
  EXPECT_NE(ev.contacts[0].side, ev.contacts[1].side);
}

TEST(TrialEvents, UnknownMarkerSetSaysWhy) {
  const exo::Trial t = exo::loadTrial({kData + "/c3d/kt_Qualisys.c3d"});
  ASSERT_FALSE(t.plates.empty());
  const exo::TrialEvents ev = exo::detectTrialEvents(t);
  EXPECT_FALSE(ev.feetFound);
  EXPECT_TRUE(ev.contacts.empty());
  EXPECT_NE(ev.whyNot.find("no built-in marker set"), std::string::npos) << ev.whyNot;
  EXPECT_NE(ev.whyNot.find("RHEE"), std::string::npos) << ev.whyNot;
}

TEST(TrialEvents, GivenSetWithoutFootLandmarks) {
  const exo::MarkerSet tiny =
      exo::parseMarkerSet(R"({"name": "tiny", "landmarks": {"RASI": "R.ASIS"}})", "test");
  const exo::TrialEvents ev = exo::detectTrialEvents(wbds(27), &tiny);
  EXPECT_FALSE(ev.feetFound);
  EXPECT_EQ(ev.whyNot,
            "marker set tiny lacks RHEE, RMT1+RMT5|RTOE, LHEE, LMT1+LMT5|LTOE, "
            "RPSI+LPSI|SACR");
}

TEST(TrialEvents, NoPlatesGivesZeniOnly) {
  const exo::TrialEvents ev =
      exo::detectTrialEvents(exo::readTrc(kData + "/opensim-rajagopal/motion_capture_walk.trc"));
  ASSERT_TRUE(ev.feetFound) << ev.whyNot;
  EXPECT_TRUE(ev.contacts.empty());
  EXPECT_FALSE(ev.events.events.empty());
  for (const auto& e : ev.events.events) EXPECT_EQ(e.source, "Zeni 2008");
  EXPECT_FALSE(ev.strides[0].empty());
  EXPECT_FALSE(ev.strides[1].empty());
}

}  // namespace
