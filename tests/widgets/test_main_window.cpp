// The workbench window: opens with the default population (real engine on the WBDS data) and
// renders a body; scrubbing changes the pose and moves the chart cursors; clicking a chart sets
// the timeline; chart data equal the result arrays; charts export; quitting mid-computation.
#include "exo/widgets/cycle_chart.hpp"
#include "exo/widgets/scene_model.hpp"
#include "exo/widgets/subject_panel.hpp"
#include "exo/widgets/timeline.hpp"
#include "exo/widgets/vtk_view.hpp"
#include "gui_test_support.hpp"
#include "main_window.hpp"
#include "synthetic_snapshot.hpp"

#include <QChart>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace exo;
using namespace exo::app;

namespace {

QImage grabView(MainWindow& w) {
  w.view()->update();
  QTest::qWait(40);
  return w.view()->grabFramebuffer();
}

bool waitSettled(MainWindow& w, int timeoutMs) {
  QSignalSpy spy(&w, &MainWindow::populationSettled);
  return spy.wait(timeoutMs);
}

std::unique_ptr<MainWindow> syntheticWindow() {
  auto w = std::make_unique<MainWindow>(guitest::SlowCompute{0}.fn());
  w->resize(1280, 800);
  w->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get()));
  w->loadPopulation("synthetic population");
  EXPECT_TRUE(waitSettled(*w, 20000));
  return w;
}

}  // namespace

TEST(MainWindow, OpensWithTheDefaultPopulationAndRendersABody) {
  MainWindow w(makeEngineCompute());
  w.resize(1280, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QImage empty = grabView(w);
  EXPECT_TRUE(w.stateText().contains("No population loaded"));
  w.loadPopulation(QStringLiteral(EXO_SHARED_DATA "/wbds"));
  ASSERT_TRUE(waitSettled(w, 180000));
  ASSERT_TRUE(w.snapshot());
  // The ten WBDS subjects are listed, each with a body model.
  EXPECT_EQ(w.subjects()->rowCount(), 10);
  int withBody = 0;
  for (const SubjectResult& s : w.snapshot()->subjects) withBody += s.scene != nullptr;
  EXPECT_GE(withBody, 9);
  EXPECT_EQ(w.currentSubject(), 0);
  const QImage body = grabView(w);
  body.save(guitest::artifactPath("main_window_default_population.png"));
  EXPECT_GT(guitest::changedFraction(empty, body), 0.03);
  // The posed body stands on the floor with a plausible height for the subject.
  const auto b = w.scene()->bodyBounds();
  const double h = w.snapshot()->subjects[0].row.info.height;
  EXPECT_GT(b[3] - b[2], 0.75 * h);
  EXPECT_LT(b[3] - b[2], 1.25 * h);
}

TEST(MainWindow, ScrubbingChangesThePoseAndMovesTheChartCursor) {
  auto w = syntheticWindow();
  w->timeline()->setTime(0);
  const QImage a = grabView(*w);
  w->timeline()->setTime(50);
  const QImage b = grabView(*w);
  w->grab().save(guitest::artifactPath("main_window_synthetic.png"));
  // body region: the middle of the 3D view
  const QRect body(a.width() / 4, a.height() / 8, a.width() / 2, a.height() * 3 / 4);
  EXPECT_GT(guitest::changedFraction(a, b, 24, body), 0.01);
  ASSERT_GT(w->charts()->count(), 0);
  for (int i = 0; i < w->charts()->count(); ++i)
    EXPECT_DOUBLE_EQ(w->charts()->chart(i)->cursorLineX(), 50.0);
  EXPECT_DOUBLE_EQ(w->scene()->time(), 50.0);
}

TEST(MainWindow, ClickingAChartSetsTheTimeline) {
  auto w = syntheticWindow();
  widgets::CycleChart* c = w->charts()->chart(0);
  ASSERT_TRUE(c);
  QTest::qWait(50);
  const QRectF plot = c->chart()->plotArea();
  const QPointF at = c->chart()->mapToPosition(QPointF(25.0, 0.0));
  const QPoint pix = c->mapFromScene(c->chart()->mapToScene(QPointF(at.x(), plot.center().y())));
  QTest::mouseClick(c->viewport(), Qt::LeftButton, {}, pix);
  EXPECT_NEAR(w->timeline()->time(), 25.0, 1.0);
  EXPECT_NEAR(w->scene()->time(), w->timeline()->time(), 1e-12);
  EXPECT_NEAR(c->cursorLineX(), w->timeline()->time(), 1e-12);
}

TEST(MainWindow, ChartDataEqualTheResultArraysForTheSelectedSubjectAndTheMean) {
  auto w = syntheticWindow();
  const SnapshotPtr snap = w->snapshot();
  ASSERT_TRUE(snap);
  for (int subject : {0, 2}) {
    w->selectSubject(subject);
    for (int ch = 0; ch < static_cast<int>(snap->charts.size()); ++ch) {
      const CurveGroup& g = snap->charts[static_cast<std::size_t>(ch)];
      widgets::CycleChart* c = w->charts()->chart(g.id);
      ASSERT_TRUE(c) << g.id.toStdString();
      for (int e = 0; e < static_cast<int>(g.entries.size()); ++e) {
        const auto& en = g.entries[static_cast<std::size_t>(e)];
        const auto subj = c->seriesPoints(e, "subject");
        const auto mean = c->seriesPoints(e, "mean");
        const auto upper = c->seriesPoints(e, "upper");
        ASSERT_EQ(subj.size(), static_cast<std::size_t>(kCycleSamples));
        ASSERT_EQ(mean.size(), static_cast<std::size_t>(kCycleSamples));
        for (int i = 0; i < kCycleSamples; ++i) {
          const auto k = static_cast<std::size_t>(i);
          EXPECT_DOUBLE_EQ(subj[k].x(), i);
          EXPECT_DOUBLE_EQ(subj[k].y(), en.perSubject[static_cast<std::size_t>(subject)][k]);
          EXPECT_DOUBLE_EQ(mean[k].y(), en.mean[k]);
          EXPECT_DOUBLE_EQ(upper[k].y(), en.mean[k] + en.sd[k]);
        }
      }
    }
  }
}

TEST(MainWindow, ChartsExportCsvPngAndSvg) {
  auto w = syntheticWindow();
  QTemporaryDir dir;
  widgets::CycleChart* c = w->charts()->chart(0);
  const QString csv = dir.filePath("c.csv"), png = dir.filePath("c.png"), svg = dir.filePath("c.svg");
  ASSERT_TRUE(c->exportCsv(csv));
  ASSERT_TRUE(c->exportPng(png));
  ASSERT_TRUE(c->exportSvg(svg));
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 2 + kCycleSamples);  // comment, header, 101 rows
  const QStringList row50 = lines[2 + 50].split(',');
  const auto& en = w->snapshot()->charts[0].entries[0];
  ASSERT_GE(row50.size(), 4);
  EXPECT_EQ(row50[0].toInt(), 50);
  EXPECT_NEAR(row50[1].toDouble(), en.mean[50], 1e-9);
  EXPECT_NEAR(row50[2].toDouble(), en.sd[50], 1e-9);
  EXPECT_NEAR(row50[3].toDouble(), en.perSubject[0][50], 1e-9);
  const QImage img(png);
  EXPECT_EQ(img.size(), QSize(800, 500));
  QFile s(svg);
  ASSERT_TRUE(s.open(QIODevice::ReadOnly));
  EXPECT_TRUE(s.readAll().contains("<svg"));
}

TEST(MainWindow, FailedLoadShowsTheNoPopulationState) {
  MainWindow w(makeEngineCompute());
  w.show();
  w.loadPopulation("/nonexistent/population");
  EXPECT_FALSE([&] {
    QSignalSpy spy(&w, &MainWindow::populationSettled);
    if (!spy.wait(20000)) return true;
    return spy.at(0).at(0).toBool();
  }());
  EXPECT_TRUE(w.stateText().contains("No population loaded"));
  EXPECT_TRUE(w.stateText().contains("/nonexistent/population"));
  EXPECT_EQ(w.subjects()->rowCount(), 0);
}

TEST(MainWindow, QuittingDuringAComputationExitsCleanly) {
  guitest::SlowCompute slow{30000};
  {
    auto w = std::make_unique<MainWindow>(slow.fn());
    w->show();
    w->loadPopulation("slow population");
    QTRY_COMPARE_WITH_TIMEOUT(slow.calls->load(), 1, 4000);
    EXPECT_TRUE(w->engine()->busy());
    w->close();
    w.reset();
  }
  EXPECT_EQ(slow.cancels->load(), 1);
}

EXO_GUI_TEST_MAIN()
