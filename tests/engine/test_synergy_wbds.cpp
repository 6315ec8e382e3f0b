// Paper III on the ten WBDS older adults with the default design: cumulative VAF of cable
// extensions, joint angles and segment angles (pooled and per subject), the thesis ordering,
// the pulley windings and the largest motor rotation.
#include "exo/cable.hpp"
#include "exo/design.hpp"
#include "exo/population.hpp"
#include "exo/pulley.hpp"
#include "exo/synergy.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <numbers>

namespace {

struct Wbds {
  exo::SynergyPopulation pop;
  exo::SynergyInput cables, joints, segments;
  exo::SynergyResult rc, rj, rs;
};

const Wbds& wbds() {
  static const Wbds w = [] {
    Wbds x;
    const exo::Population folder = exo::loadPopulation(std::string(EXO_SHARED_DATA) + "/wbds");
    x.pop = exo::synergyPopulation(exo::computePopulation(folder, {}));
    exo::CableEvaluator ev(x.pop.cables);
    const auto cr = ev.evaluate(exo::defaultDesign());
    x.cables = exo::cableSynergyInput(*cr, x.pop.cables.get());
    x.joints = exo::angleSynergyInput(x.pop.kinematics, exo::SynergyVariables::JointAngles);
    x.segments = exo::angleSynergyInput(x.pop.kinematics, exo::SynergyVariables::SegmentAngles);
    x.rc = exo::analyzeSynergies(x.cables, {.nstar = 1});
    x.rj = exo::analyzeSynergies(x.joints, {.nstar = 1});
    x.rs = exo::analyzeSynergies(x.segments, {.nstar = 1});
    for (const auto& n : x.pop.notes) std::cout << "note: " << n << "\n";
    std::cout << exo::formatVafTable(x.rc) << exo::formatVafTable(x.rs)
              << exo::formatVafTable(x.rj);
    return x;
  }();
  return w;
}

TEST(SynergyWbds, TenOlderAdultsAreUsed) {
  EXPECT_EQ(wbds().pop.cables->subjects.size(), 10u);
  EXPECT_EQ(wbds().cables.Q.rows(), 1010);
}

TEST(SynergyWbds, CableExtensionsBeatSegmentAnglesBeatJointAngles) {
  const auto& w = wbds();
  // Thesis ordering of the first component's VAF (Paper III Fig. 8), pooled and per subject.
  EXPECT_GT(w.rc.pooled.vaf(0), w.rs.pooled.vaf(0));
  EXPECT_GT(w.rs.pooled.vaf(0), w.rj.pooled.vaf(0));
  EXPECT_GT(w.rc.subjectCumulativeVaf.mean(0), w.rs.subjectCumulativeVaf.mean(0));
  EXPECT_GT(w.rs.subjectCumulativeVaf.mean(0), w.rj.subjectCumulativeVaf.mean(0));
  // The thesis reports ~94 %; at least 85 % with the default design.
  EXPECT_GE(w.rc.pooled.vaf(0), 0.85);
  EXPECT_GE(w.rc.subjectCumulativeVaf.mean(0), 0.85);
  // ... with a smaller spread across subjects than the angles.
  EXPECT_LT(w.rc.subjectCumulativeVaf.sd(0), w.rj.subjectCumulativeVaf.sd(0));
}

TEST(SynergyWbds, ReconstructionAndCascadeOnThePopulation) {
  const auto& w = wbds();
  for (int ns = 1; ns <= 3; ++ns) {
    const auto r = exo::analyzeSynergies(w.cables, {.nstar = ns, .perSubject = false});
    exo::PulleyOptions po;
    po.nstar = ns;
    const auto d = exo::designPulleys(w.cables, r, po);
    const Eigen::MatrixXd dl = exo::cascadeDisplacement(exo::motorAngles(r.pooled, ns, d.C),
                                                        d.radius, d.angleOffset, d.Ck);
    EXPECT_LT((dl - r.reconstruction.Qhat * d.wearerHeight).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(r.reconstruction.r2.mean(), r.pooled.cumulativeVaf(ns - 1), 1e-10);
  }
  const auto full = exo::analyzeSynergies(w.cables, {.nstar = 6, .perSubject = false});
  EXPECT_LT((full.reconstruction.Qhat - w.cables.Q).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SynergyWbds, PulleysOfTheFirstMotor) {
  const auto& w = wbds();
  exo::PulleyOptions po;  // C from the 19 mm maximum radius
  const auto d = exo::designPulleys(w.cables, w.rc, po);
  std::printf("motor 1 radii (mm), C = %.5g, wearer %.3f m:\n", d.C, d.wearerHeight);
  for (const auto& p : d.pulleys)
    std::printf("  %-8s %8.2f  travel %6.1f mm\n", p.dofName.c_str(), 1000 * p.radius,
                1000 * p.travel);
  const double deg = d.swings[0].range * 180 / std::numbers::pi;
  std::printf("largest rotation %.1f deg over %.1f %% of the cycle\n", deg,
              100 * d.swings[0].cycleFraction);
  if (d.torque)
    std::printf("peak motor torque %.1f mN·m (no cancellation %.1f)\n",
                1000 * d.torque->peakMotorTorque(0), 1000 * d.torque->peakMotorTorqueNoCancel(0));
  // At the Paper II hip pulley (12.6 mm) the thesis saw > 250° within ~40 % of the cycle.
  po.maxRadius = 0.0126;
  const auto d2 = exo::designPulleys(w.cables, w.rc, po);
  std::printf("at 12.6 mm: largest rotation %.1f deg over %.1f %% of the cycle\n",
              d2.swings[0].range * 180 / std::numbers::pi, 100 * d2.swings[0].cycleFraction);
  EXPECT_NEAR(d2.swings[0].range * 0.0126, d.swings[0].range * 0.019, 1e-12);
  // Default design: the left and right pulleys of every joint wind in opposite directions.
  for (int j = 0; j < 3; ++j)
    EXPECT_EQ(d.pulleys[j].direction, -d.pulleys[j + 3].direction) << d.pulleys[j].dofName;
  // One motor driving all six cables: the opposite windings cancel part of the load torque.
  ASSERT_TRUE(d.torque.has_value());
  EXPECT_LT(d.torque->peakMotorTorque(0), d.torque->peakMotorTorqueNoCancel(0));
}

double firstVaf(const exo::Design& design) {
  const auto& w = wbds();
  exo::CableEvaluator ev(w.pop.cables);
  const auto in = exo::cableSynergyInput(*ev.evaluate(design), w.pop.cables.get());
  return exo::analyzeSynergies(in, {.nstar = 1, .perSubject = false}).pooled.vaf(0);
}

TEST(SynergyWbds, BackpackDepthAndViaOffsetsMoveTheFirstComponent) {
  const double base = firstVaf(exo::defaultDesign());
  auto deep = exo::defaultDesign();
  for (auto& s : deep.subsystems) s.exit.backpackLength = 0.45;
  auto onAxis = exo::defaultDesign();
  for (auto& s : onAxis.subsystems) {
    for (auto& v : s.via) v.ap = 0;
    s.anchor.ap = 0;
  }
  auto flat = exo::defaultDesign();
  for (auto& s : flat.subsystems) s.exit.backpackLength = 0.10;
  const double vDeep = firstVaf(deep), vAxis = firstVaf(onAxis), vFlat = firstVaf(flat);
  std::printf(
      "VAF1: default %.2f %%, backpack 0.45 m %.2f %%, no via/anchor offsets %.2f %%, "
      "backpack 0.10 m %.2f %%\n",
      100 * base, 100 * vDeep, 100 * vAxis, 100 * vFlat);
  EXPECT_GT(vDeep, base + 0.01);
  EXPECT_GT(vAxis, base + 0.02);
  EXPECT_LT(vFlat, base - 0.10);
}

}  // namespace
