// The thesis population (WBDS 27, 28, 29, 31, 33, 34, 35, 37, 41, 42) with the default design
// against Paper II's headline figures (METHOD.md section 8), in range.
#include "exo/cable.hpp"
#include "exo/error.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace exo;

namespace {

std::shared_ptr<const CablePopulation> thesisPopulation() {
  static std::shared_ptr<const CablePopulation> pop =
      cablePopulationAvailable() ? loadCablePopulation(std::string(EXO_SHARED_DATA) + "/wbds")
                                 : nullptr;
  return pop;
}

}  // namespace

TEST(CablePopulation, DefaultDesignReproducesPaperIIInRange) {
  if (!cablePopulationAvailable()) GTEST_SKIP() << "no dynamics pipeline in this build";
  const auto pop = thesisPopulation();
  ASSERT_EQ(pop->subjects.size(), 10u);
  CableEvaluator ev(pop);
  Design d = defaultDesign();
  const auto res = ev.evaluate(d);
  const SubsystemResult* hip = res->find(Joint::Hip, Side::Right);
  const SubsystemResult* ankle = res->find(Joint::Ankle, Side::Right);
  ASSERT_TRUE(hip && ankle);
  std::printf("%-4s %10s %12s %10s %12s %12s %12s %11s\n", "subj", "hip T (N)", "hip τm mN·m",
              "ank T (N)", "ank τm mN·m", "hip idle %", "hip short cm", "ank short cm");
  double hipTorqueMean = 0, ankleTorqueMean = 0;
  for (std::size_t s = 0; s < pop->subjects.size(); ++s) {
    const CableSubjectSummary& h = hip->summary[s];
    const CableSubjectSummary& a = ankle->summary[s];
    std::printf("%-4s %10.1f %12.1f %10.1f %12.1f %6.0f–%-5.0f %12.1f %11.1f\n",
                pop->subjects[s].id.c_str(), h.peakTension, 1e3 * h.peakMotorTorque, a.peakTension,
                1e3 * a.peakMotorTorque, h.longestIdle.start, h.longestIdle.end,
                100 * h.maxShortening, 100 * a.maxShortening);
    hipTorqueMean += h.peakMotorTorque / 10;
    ankleTorqueMean += a.peakMotorTorque / 10;
    // Paper II: hip cable force peaks ~40–150 N across subjects for 30 % of the hip moment.
    EXPECT_GT(h.peakTension, 20) << pop->subjects[s].id;
    EXPECT_LT(h.peakTension, 250) << pop->subjects[s].id;
    // Motor torque peaks: hip ~20–60 mN·m, ankle ~60–115 mN·m (factor-of-two bounds).
    EXPECT_GT(h.peakMotorTorque, 0.010) << pop->subjects[s].id;
    EXPECT_LT(h.peakMotorTorque, 0.100) << pop->subjects[s].id;
    EXPECT_GT(a.peakMotorTorque, 0.030) << pop->subjects[s].id;
    EXPECT_LT(a.peakMotorTorque, 0.200) << pop->subjects[s].id;
    // Hip cable idle (it would have to push) between ~40 % and ~85 %: most of 40–80 % idle,
    // working in the loading response (2–15 %) and in late swing (90–100 %).
    int idleMid = 0, idleEarly = 0, idleLate = 0;
    for (int i = 40; i <= 80; ++i) idleMid += hip->tension.perSubject(i, s) == 0 ? 1 : 0;
    for (int i = 2; i <= 15; ++i) idleEarly += hip->tension.perSubject(i, s) == 0 ? 1 : 0;
    for (int i = 90; i <= 100; ++i) idleLate += hip->tension.perSubject(i, s) == 0 ? 1 : 0;
    std::printf("     hip idle runs:");
    for (const PhaseInterval& p : h.idle) std::printf(" %.0f–%.0f", p.start, p.end);
    std::printf("\n");
    EXPECT_GE(idleMid, 25) << pop->subjects[s].id;  // ≥ 60 % of 40–80 % (27: 26 of 41)
    EXPECT_LE(idleEarly, 3) << pop->subjects[s].id;
    EXPECT_LE(idleLate, 3) << pop->subjects[s].id;
    // Maximum shortening ~12 cm (hip) and ~15 cm (ankle).
    EXPECT_GT(h.maxShortening, 0.05) << pop->subjects[s].id;
    EXPECT_LT(h.maxShortening, 0.20) << pop->subjects[s].id;
    EXPECT_GT(a.maxShortening, 0.05) << pop->subjects[s].id;
    EXPECT_LT(a.maxShortening, 0.25) << pop->subjects[s].id;
  }
  std::printf("mean peak motor torque: hip %.1f mN·m, ankle %.1f mN·m\n", 1e3 * hipTorqueMean,
              1e3 * ankleTorqueMean);
  EXPECT_GT(hipTorqueMean, 0.020);
  EXPECT_LT(hipTorqueMean, 0.060);
  EXPECT_GT(ankleTorqueMean, 0.040);
  EXPECT_LT(ankleTorqueMean, 0.115);
}

TEST(CablePopulation, BodyStiffnessShiftOfSubject29) {
  if (!cablePopulationAvailable()) GTEST_SKIP() << "no dynamics pipeline in this build";
  const auto pop = thesisPopulation();
  CableEvaluator ev(pop);
  Design d = defaultDesign();
  for (auto& c : d.subsystems) c.cableStiffness = 6e6;  // Paper II Fig. 7
  const auto res = ev.evaluate(d);
  const SubsystemResult* hip = res->find(Joint::Hip, Side::Right);
  for (std::size_t s = 0; s < pop->subjects.size(); ++s) {
    if (pop->subjects[s].id != "29") continue;
    const double shift = hip->summary[s].maxElongation;
    std::printf("subject 29: body + cable elongation up to %.1f cm (Paper II: up to ~11 cm)\n",
                100 * shift);
    EXPECT_GT(shift, 0.05);
    EXPECT_LT(shift, 0.16);
    return;
  }
  FAIL() << "subject 29 missing";
}

TEST(CablePopulation, LeftAndRightLegsAgree) {
  if (!cablePopulationAvailable()) GTEST_SKIP() << "no dynamics pipeline in this build";
  const auto pop = thesisPopulation();
  CableEvaluator ev(pop);
  const auto res = ev.evaluate(defaultDesign());
  for (Joint j : {Joint::Hip, Joint::Ankle}) {
    const SubsystemResult* r = res->find(j, Side::Right);
    const SubsystemResult* l = res->find(j, Side::Left);
    double pr = 0, pl = 0, sr = 0, sl = 0;
    for (std::size_t s = 0; s < pop->subjects.size(); ++s) {
      pr += r->summary[s].peakTension / 10;
      pl += l->summary[s].peakTension / 10;
      sr += r->summary[s].maxShortening / 10;
      sl += l->summary[s].maxShortening / 10;
    }
    std::printf(
        "%s: mean peak tension R %.1f N, L %.1f N; mean max shortening R %.1f cm, L %.1f cm\n",
        jointName(j), pr, pl, 100 * sr, 100 * sl);
    EXPECT_NEAR(pl / pr, 1.0, 0.4);
    EXPECT_NEAR(sl / sr, 1.0, 0.3);
  }
}
