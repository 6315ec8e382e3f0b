// Sweeps: cells agree with the evaluator, threads agree, cancellation and progress work.
#include "exo/cable.hpp"
#include "exo/error.hpp"
#include "exo/sweep.hpp"
#include "test_cable_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace exo;
using namespace exo::testing;

namespace {

std::shared_ptr<const CablePopulation> pop3() {
  auto pop = std::make_shared<CablePopulation>();
  for (int k = 0; k < 3; ++k) {
    CableSubject s = makeSubject(
        [&](Side side, int i) {
          const double phi = i < kCycleSamples ? i / 100.0 : (side == Side::Right ? 0.0 : 0.5);
          LegConfig c = gaitConfig(side, phi);
          c.knee *= 1.0 + 0.1 * k;
          return poseOf(side, c);
        },
        1.6 + 0.05 * k);
    for (auto& leg : s.legs)
      for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < kCycleSamples; ++i)
          leg.moment[static_cast<std::size_t>(j)][i] = 30 * std::sin(2 * M_PI * i / 100.0 + j + k);
        leg.momentSmoothed[static_cast<std::size_t>(j)] = leg.moment[static_cast<std::size_t>(j)];
      }
    pop->subjects.push_back(std::move(s));
  }
  return pop;
}

SweepRequest fig5Request() {
  SweepRequest req;
  req.design = defaultDesign();
  for (auto& c : req.design.subsystems) c.assistance = 0.3;
  req.x = {req.design.find(Joint::Hip, Side::Right), -1, 0.1, 0.9, 9};
  req.y = {req.design.find(Joint::Knee, Side::Right), 0, 0.2, 1.0, 5};
  return req;
}

}  // namespace

TEST(Sweep, CellsMatchTheEvaluator) {
  auto pop = pop3();
  const SweepRequest req = fig5Request();
  const auto res = runSweep(*pop, req);
  ASSERT_FALSE(res->cancelled);
  EXPECT_EQ(res->completed, 45);
  EXPECT_TRUE(res->problems.empty());
  ASSERT_EQ(res->outputs.size(), 2u);
  CableEvaluator ev(pop);
  double worst = 0;
  for (int iy : {0, 3})
    for (int ix : {0, 4, 8}) {
      Design d = req.design;
      d.subsystems[static_cast<std::size_t>(req.x.subsystem)].anchor.c = res->xs[ix];
      d.subsystems[static_cast<std::size_t>(req.y.subsystem)].via[0].c = res->ys[iy];
      const auto r = ev.evaluate(d);
      for (const SweepOutput& o : res->outputs) {
        const SubsystemResult& sr = *r->subsystems[static_cast<std::size_t>(o.subsystem)];
        const int j = static_cast<int>(sr.subsystem.joint);
        for (int jj = 0; jj < 3; ++jj) {
          const double m = sr.momentArm[static_cast<std::size_t>(jj)][2].perSubject.mean();
          worst = std::max(worst, std::abs(o.flexionArm[static_cast<std::size_t>(jj)](iy, ix) - m));
        }
        double peakT = 0, peakS = 0;
        for (const auto& s : sr.summary) {
          peakT += s.peakTension / 3;
          peakS += s.peakSideMoment / 3;
        }
        EXPECT_NEAR(o.peakTension(iy, ix), peakT, 1e-9 * std::max(1.0, peakT));
        EXPECT_NEAR(o.peakSideMoment(iy, ix), peakS, 1e-9 * std::max(1.0, peakS));
        (void)j;
      }
    }
  EXPECT_LT(worst, 1e-14);
  // The hip moment arm depends on the hip anchor only; the knee's on the knee via point too.
  const SweepOutput& hip = res->outputs[0];
  EXPECT_EQ(hip.flexionArm[0](0, 4), hip.flexionArm[0](4, 4));
  EXPECT_NE(hip.flexionArm[0](0, 0), hip.flexionArm[0](0, 8));
  std::printf("hip flexion arm (mean, m) at c = 0.1 … 0.9:");
  for (int ix = 0; ix < 9; ++ix) std::printf(" %.4f", hip.flexionArm[0](0, ix));
  std::printf("\n");
}

TEST(Sweep, ThreadCountDoesNotChangeResults) {
  auto pop = pop3();
  SweepRequest req = fig5Request();
  req.threads = 1;
  const auto a = runSweep(*pop, req);
  req.threads = 3;
  const auto b = runSweep(*pop, req);
  for (std::size_t k = 0; k < a->outputs.size(); ++k) {
    EXPECT_EQ(a->outputs[k].peakTension, b->outputs[k].peakTension);
    EXPECT_EQ(a->outputs[k].flexionArm[1], b->outputs[k].flexionArm[1]);
  }
}

TEST(Sweep, ProgressAndCancellation) {
  auto pop = pop3();
  SweepRequest req = fig5Request();
  req.x.steps = 20;
  req.y.steps = 20;
  int last = 0, calls = 0;
  bool monotone = true;
  const auto full = runSweep(*pop, req, nullptr, [&](int done, int total) {
    monotone = monotone && done > last && total == 400;
    last = done;
    ++calls;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 400);
  EXPECT_LE(calls, 101);
  EXPECT_FALSE(full->cancelled);

  std::atomic<bool> cancel{true};
  const auto none = runSweep(*pop, req, &cancel);
  EXPECT_TRUE(none->cancelled);
  EXPECT_EQ(none->completed, 0);
  EXPECT_TRUE(std::isnan(none->outputs[0].peakTension(0, 0)));

  std::atomic<bool> stop{false};
  req.threads = 2;
  const auto part = runSweep(*pop, req, &stop, [&](int done, int) {
    if (done >= 100) stop = true;
  });
  EXPECT_TRUE(part->cancelled);
  EXPECT_GE(part->completed, 100);
  EXPECT_LT(part->completed, 400);
}

TEST(Sweep, BadAxesAreRefusedByName) {
  auto pop = pop3();
  SweepRequest req = fig5Request();
  req.x.from = -0.5;
  try {
    runSweep(*pop, req);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().field, "x.from");
  }
  req = fig5Request();
  req.y.point = 5;
  EXPECT_THROW(runSweep(*pop, req), InputError);
  req = fig5Request();
  req.x = {req.design.find(Joint::Ankle, Side::Right), -1, 0, 1, 5};  // heel anchor
  EXPECT_THROW(runSweep(*pop, req), InputError);
}
