#pragma once
// Shared helpers of the GUI tests: a main() that creates the QApplication with the VTK bridge's
// surface format, and image comparison for framebuffer grabs.
#include "exo/widgets/vtk_view.hpp"

#include <gtest/gtest.h>
#include <QApplication>
#include <QImage>
#include <QRect>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <cmath>
#include <cstdlib>

namespace exo::guitest {

/// Mean absolute per-channel difference (0–255) of two images inside `roi` (whole image if
/// null); both images are converted to RGB32; returns 255 when sizes differ.
inline double meanAbsDiff(const QImage& a, const QImage& b, QRect roi = {}) {
  if (a.size() != b.size() || a.isNull()) return 255.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  if (roi.isNull()) roi = x.rect();
  roi = roi.intersected(x.rect());
  double sum = 0;
  long long n = 0;
  for (int r = roi.top(); r <= roi.bottom(); ++r) {
    const QRgb* pa = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const QRgb* pb = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = roi.left(); c <= roi.right(); ++c) {
      sum += std::abs(qRed(pa[c]) - qRed(pb[c])) + std::abs(qGreen(pa[c]) - qGreen(pb[c])) +
             std::abs(qBlue(pa[c]) - qBlue(pb[c]));
      n += 3;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

/// Fraction of pixels inside roi whose colour differs by more than `tol` in any channel.
inline double changedFraction(const QImage& a, const QImage& b, int tol = 24, QRect roi = {}) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  if (roi.isNull()) roi = x.rect();
  roi = roi.intersected(x.rect());
  long long changed = 0, n = 0;
  for (int r = roi.top(); r <= roi.bottom(); ++r) {
    const QRgb* pa = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const QRgb* pb = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = roi.left(); c <= roi.right(); ++c, ++n) {
      if (std::abs(qRed(pa[c]) - qRed(pb[c])) > tol ||
          std::abs(qGreen(pa[c]) - qGreen(pb[c])) > tol ||
          std::abs(qBlue(pa[c]) - qBlue(pb[c])) > tol)
        ++changed;
    }
  }
  return n ? static_cast<double>(changed) / static_cast<double>(n) : 0.0;
}

/// Where test artefacts (grabs) go: $EXO_GUI_ARTIFACTS or the working directory.
inline QString artifactPath(const QString& name) {
  const char* dir = std::getenv("EXO_GUI_ARTIFACTS");
  return (dir ? QString::fromLocal8Bit(dir) : QStringLiteral(".")) + "/" + name;
}

}  // namespace exo::guitest

/// main() for GUI test programs: QApplication (xcb under Xvfb) + GoogleTest.
#define EXO_GUI_TEST_MAIN()                                                   \
  int main(int argc, char** argv) {                                           \
    QSurfaceFormat::setDefaultFormat(exo::widgets::VtkView::defaultFormat()); \
    QStandardPaths::setTestModeEnabled(true);                                 \
    QApplication app(argc, argv);                                             \
    QApplication::setOrganizationName("ExosuitWorkbenchTests");               \
    ::testing::InitGoogleTest(&argc, argv);                                   \
    return RUN_ALL_TESTS();                                                   \
  }
