// Engine thread: latest-wins coalescing (none lost at the end), cancellation, progress, and a
// clean quit while a computation is running.
#include "engine_worker.hpp"
#include "gui_test_support.hpp"
#include "synthetic_snapshot.hpp"

#include <QSignalSpy>
#include <QTest>
#include <QTimer>

using namespace exo;
using namespace exo::app;

TEST(EngineWorker, RequestsFasterThanTheEngineAreCoalescedLastWins) {
  guitest::SlowCompute slow{100};
  EngineClient client(slow.fn());
  std::vector<QString> delivered;
  QObject::connect(&client, &EngineClient::resultReady,
                   [&](const SnapshotPtr& s) { delivered.push_back(s->source); });
  for (int i = 0; i < 20; ++i) {
    EngineRequest r;
    r.populationDir = QString("request %1").arg(i);
    client.post(r);
  }
  EXPECT_TRUE(client.busy());
  QTRY_VERIFY_WITH_TIMEOUT(!client.busy(), 20000);
  // The first request started at once; the 19 others collapsed into one pending request.
  EXPECT_EQ(client.postedCount(), 20);
  EXPECT_EQ(client.startedCount(), 2);
  EXPECT_EQ(client.coalescedCount(), 18);
  EXPECT_EQ(slow.calls->load(), 2);
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_EQ(delivered.front(), "request 0");
  EXPECT_EQ(delivered.back(), "request 19");  // the last one is never lost
}

TEST(EngineWorker, GuiThreadIsNotBlockedWhileComputing) {
  guitest::SlowCompute slow{300};
  EngineClient client(slow.fn());
  QSignalSpy progress(&client, &EngineClient::progress);
  QSignalSpy done(&client, &EngineClient::resultReady);
  client.post({});
  // The event loop keeps running (timers fire) while the engine works.
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(10);
  QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 10000);
  EXPECT_GT(ticks, 5);
  EXPECT_GT(progress.count(), 3);
  const SnapshotPtr s = done.at(0).at(0).value<SnapshotPtr>();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->subjects.size(), 3u);
}

TEST(EngineWorker, CancelStopsTheComputationAndDropsThePendingRequest) {
  guitest::SlowCompute slow{5000};
  EngineClient client(slow.fn());
  QSignalSpy cancelled(&client, &EngineClient::cancelled);
  QSignalSpy done(&client, &EngineClient::resultReady);
  client.post({});
  client.post({});  // pending
  QTest::qWait(50);
  client.cancel();
  QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 4000);
  QTRY_VERIFY_WITH_TIMEOUT(!client.busy(), 4000);
  EXPECT_EQ(done.count(), 0);
  EXPECT_EQ(slow.calls->load(), 1);  // the pending request was dropped
  EXPECT_EQ(slow.cancels->load(), 1);
}

TEST(EngineWorker, FailuresAreReportedWithTheirMessage) {
  EngineClient client(
      [](const EngineRequest&, const ProgressFn&, const CancelToken&) -> SnapshotPtr {
        throw std::runtime_error("bad trial file x.txt, line 3");
      });
  QSignalSpy failed(&client, &EngineClient::failed);
  client.post({});
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 4000);
  EXPECT_EQ(failed.at(0).at(0).toString(), "bad trial file x.txt, line 3");
  QTRY_VERIFY_WITH_TIMEOUT(!client.busy(), 4000);
}

TEST(EngineWorker, QuittingDuringAComputationExitsCleanly) {
  guitest::SlowCompute slow{20000};
  {
    auto client = std::make_unique<EngineClient>(slow.fn());
    client->post({});
    QTRY_COMPARE_WITH_TIMEOUT(slow.calls->load(), 1, 4000);
    client.reset();  // cancels and joins the engine thread
  }
  EXPECT_EQ(slow.cancels->load(), 1);  // the computation saw the cancel and returned
}

EXO_GUI_TEST_MAIN()
