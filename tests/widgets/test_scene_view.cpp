// 3D view: the Qt 6 ↔ VTK bridge renders the body scene under Xvfb; poses follow the segment
// frames; the rendering matches a checked-in baseline within a tolerance.
#include "exo/widgets/scene_model.hpp"
#include "exo/widgets/vtk_view.hpp"
#include "gui_test_support.hpp"
#include "synthetic_gait.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QDir>
#include <QTest>

using namespace exo;
using namespace exo::widgets;

namespace {

std::shared_ptr<SceneInput> syntheticInput() {
  auto in = std::make_shared<SceneInput>();
  auto k = std::make_shared<Kinematics>(guitest::makeSyntheticKinematics());
  in->strideStartFrame = 0;
  in->strideEndFrame = 110;  // one stride of 1.1 s at 100 Hz
  // A vertical ground reaction under the right heel during early stance.
  SceneForce f;
  f.side = Side::Right;
  f.force = Track::Zero(k->frameCount, 3);
  f.cop = Track::Zero(k->frameCount, 3);
  for (int i = 0; i < k->frameCount; ++i) {
    const double p = std::fmod(i / 110.0, 1.0);
    f.force(i, 1) = p < 0.6 ? 750 * std::sin(p / 0.6 * 3.14159) : 0;
    f.cop.row(i) = k->leg(Side::Right).heel.row(i);
    f.cop(i, 1) = 0;
  }
  in->forces.push_back(f);
  ScenePlate pl;
  pl.name = "plate 1";
  pl.corners = {Vec3(-0.2, 0, -0.3), Vec3(0.3, 0, -0.3), Vec3(0.3, 0, 0.3), Vec3(-0.2, 0, 0.3)};
  in->plates.push_back(pl);
  // A right hip cable: backpack exit point → anchor on the thigh at 60 %, behind the leg.
  SceneCable c;
  c.name = "right hip";
  c.side = Side::Right;
  Track exit(k->frameCount, 3), anchor(k->frameCount, 3);
  for (int i = 0; i < k->frameCount; ++i) {
    const SegmentPose pp = interpolatePose(*k, SegmentId::Pelvis, i);
    const SegmentPose pt = interpolatePose(*k, SegmentId::RThigh, i);
    exit.row(i) = (pp.origin + pp.R * Vec3(-0.35, -0.05, 0.09)).transpose();
    anchor.row(i) = (pt.origin + pt.R * Vec3(-0.08, -0.6 * 0.42, 0)).transpose();
  }
  c.points = {exit, anchor};
  c.tension = Eigen::VectorXd::LinSpaced(k->frameCount, 0, 150);
  in->cables.push_back(c);
  in->kinematics = k;
  in->label = "synthetic subject";
  return in;
}

QImage render(VtkView& view) {
  view.update();
  QTest::qWait(30);
  return view.grabFramebuffer();
}

class SceneViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view = std::make_unique<VtkView>();
    view->resize(640, 480);
    view->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    scene = std::make_unique<SceneModel>(view->renderer());
  }
  void TearDown() override {
    scene.reset();
    view.reset();
  }
  std::unique_ptr<VtkView> view;
  std::unique_ptr<SceneModel> scene;
};

}  // namespace

TEST(ScenePose, InterpolationReproducesFramesAndSlerps) {
  const Kinematics k = guitest::makeSyntheticKinematics();
  const SegmentPose p10 = interpolatePose(k, SegmentId::RThigh, 10.0);
  EXPECT_TRUE(p10.R.isApprox(k.segment(SegmentId::RThigh).R[10], 1e-12));
  EXPECT_TRUE(p10.origin.isApprox(k.segment(SegmentId::RThigh).origin.row(10).transpose(), 1e-12));
  // Between frames about a single axis (Z): the angle is the mean of the two angles.
  const SegmentPose mid = interpolatePose(k, SegmentId::RThigh, 10.5);
  const auto& R = k.segment(SegmentId::RThigh).R;
  const double a0 = std::atan2(R[10](1, 0), R[10](0, 0)), a1 = std::atan2(R[11](1, 0), R[11](0, 0));
  EXPECT_NEAR(std::atan2(mid.R(1, 0), mid.R(0, 0)), 0.5 * (a0 + a1), 1e-12);
  // Clamped outside the track.
  EXPECT_TRUE(interpolatePose(k, SegmentId::RThigh, -5).R.isApprox(R[0], 1e-12));
  SceneInput in;
  in.strideStartFrame = 20;
  in.strideEndFrame = 130;
  EXPECT_DOUBLE_EQ(frameAtPercent(in, 0), 20);
  EXPECT_DOUBLE_EQ(frameAtPercent(in, 50), 75);
  EXPECT_DOUBLE_EQ(frameAtPercent(in, 100), 130);
}

TEST_F(SceneViewTest, BodyRendersAndDiffersFromEmptyScene) {
  scene->applyCamera(CameraPreset::Sagittal);
  const QImage empty = render(*view);
  ASSERT_FALSE(empty.isNull());
  scene->setInput(syntheticInput());
  scene->applyCamera(CameraPreset::Sagittal);
  scene->setTime(10);
  const QImage body = render(*view);
  body.save(guitest::artifactPath("scene_sagittal.png"));
  // The body covers a sizeable part of the view: many pixels differ from the empty scene.
  EXPECT_GT(guitest::changedFraction(empty, body), 0.03);
  // Not black: the VTK image reached Qt's framebuffer.
  const QImage small = body.scaled(1, 1, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  EXPECT_GT(qGray(small.pixel(0, 0)), 60);
  // Body bounds: the subject stands on the floor and is about 1.7 m tall in this pattern.
  const auto b = scene->bodyBounds();
  EXPECT_GT(b[3] - b[2], 1.4);
  EXPECT_LT(b[3] - b[2], 2.0);
  EXPECT_LT(b[2], 0.1);
  // Against the checked-in baseline (regenerate with EXO_UPDATE_BASELINES=1).
  const QString baseline =
      QStringLiteral(EXO_SOURCE_DIR "/tests/widgets/baselines/scene_sagittal.png");
  if (std::getenv("EXO_UPDATE_BASELINES")) {
    QDir().mkpath(QFileInfo(baseline).path());
    body.save(baseline);
  }
  const QImage ref(baseline);
  ASSERT_FALSE(ref.isNull()) << "missing baseline " << baseline.toStdString();
  EXPECT_LT(guitest::meanAbsDiff(ref, body), 3.0);
  EXPECT_LT(guitest::changedFraction(ref, body, 40), 0.02);
}

TEST_F(SceneViewTest, ScrubbingChangesThePoseInTheBodyRegion) {
  scene->setInput(syntheticInput());
  scene->applyCamera(CameraPreset::Sagittal);
  scene->setTime(0);
  const QImage a = render(*view);
  scene->setTime(60);
  const QImage b = render(*view);
  b.save(guitest::artifactPath("scene_sagittal_60.png"));
  // The legs swap: the lower half of the view (legs) changes, and more than a sliver.
  const QRect legs(0, a.height() / 2, a.width(), a.height() / 2);
  EXPECT_GT(guitest::changedFraction(a, b, 24, legs), 0.01);
  scene->setTime(0);
  const QImage c = render(*view);
  EXPECT_LT(guitest::meanAbsDiff(a, c), 0.5);  // same time, same picture
}

TEST_F(SceneViewTest, CameraPresetsAndMouseOrbitMoveTheView) {
  scene->setInput(syntheticInput());
  scene->applyCamera(CameraPreset::Sagittal);
  const QImage sag = render(*view);
  scene->applyCamera(CameraPreset::Frontal);
  const QImage front = render(*view);
  scene->applyCamera(CameraPreset::ThreeQuarter);
  const QImage tq = render(*view);
  tq.save(guitest::artifactPath("scene_threequarter.png"));
  EXPECT_GT(guitest::changedFraction(sag, front), 0.02);
  EXPECT_GT(guitest::changedFraction(front, tq), 0.02);
  // Orbit: a left drag on the view rotates the camera.
  double before[3];
  view->renderer()->GetActiveCamera()->GetPosition(before);
  QTest::mousePress(view.get(), Qt::LeftButton, {}, QPoint(300, 240));
  for (int x = 300; x <= 400; x += 10) QTest::mouseMove(view.get(), QPoint(x, 240), 5);
  QTest::mouseRelease(view.get(), Qt::LeftButton, {}, QPoint(400, 240));
  double after[3];
  view->renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_GT(std::hypot(after[0] - before[0], after[2] - before[2]), 0.1);
}

EXO_GUI_TEST_MAIN()
