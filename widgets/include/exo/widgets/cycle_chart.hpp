#pragma once
/// \file cycle_chart.hpp
/// Charts of quantities over the normalized gait cycle (0–100 %, exo::kCycleSamples samples):
/// per curve the population mean ± SD band and the selected subject's curve, a time cursor,
/// click-to-set-time, and export to CSV, PNG and SVG. The chart only displays the arrays it is
/// given; it computes nothing.
///
/// Thread contract: GUI thread only.

#include <QChartView>
#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

class QLineSeries;
class QAreaSeries;
class QValueAxis;
class QGridLayout;
class QLabel;

namespace exo::widgets {

/// One quantity on a chart. Any of the vectors may be empty (not drawn); non-empty vectors
/// have exo::kCycleSamples values at 0, 1, ..., 100 % of the cycle.
struct ChartCurve {
  QString name;  ///< "right hip", "left hip (assisted)", ...
  QColor color;
  std::vector<double> mean;     ///< population mean
  std::vector<double> sd;       ///< population SD (band = mean ± sd)
  std::vector<double> subject;  ///< the selected subject
  bool dashed = false;          ///< e.g. the assisted moment
};

/// Content of one chart.
struct ChartSpec {
  QString id;      ///< stable key ("moment.hip")
  QString title;   ///< "Hip flexion moment"
  QString yLabel;  ///< "N·m/kg"
  QString xLabel;  ///< x-axis title; empty = "% gait cycle"
  std::vector<ChartCurve> curves;
};

class CycleChart : public QChartView {
  Q_OBJECT
 public:
  explicit CycleChart(QWidget* parent = nullptr);
  void setSpec(const ChartSpec& spec);
  const ChartSpec& spec() const { return spec_; }
  /// Moves the vertical time cursor (percent of cycle).
  void setCursor(double percent);
  double cursor() const { return cursor_; }
  /// The points of a drawn series, for tests: `which` = "mean", "subject", "upper", "lower".
  std::vector<QPointF> seriesPoints(int curve, const QString& which) const;
  /// The x of the cursor line as drawn.
  double cursorLineX() const;
  /// Percent of cycle under widget pixel `pos` (clamped to 0–100).
  double percentAt(QPoint pos) const;

  bool exportCsv(const QString& path) const;
  bool exportPng(const QString& path, QSize size = {800, 500});
  bool exportSvg(const QString& path, QSize size = {800, 500});

 signals:
  /// The user clicked the plot area at `percent` of the cycle.
  void timeClicked(double percent);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;

 private:
  struct Drawn {
    QLineSeries* mean = nullptr;
    QLineSeries* subject = nullptr;
    QLineSeries* upper = nullptr;
    QLineSeries* lower = nullptr;
    QAreaSeries* band = nullptr;
  };
  void updateCursorSeries();
  ChartSpec spec_;
  std::vector<Drawn> drawn_;
  QLineSeries* cursorSeries_ = nullptr;
  QValueAxis* ax_ = nullptr;
  QValueAxis* ay_ = nullptr;
  double cursor_ = 0;
  double yMin_ = -1, yMax_ = 1;
};

/// A grid of CycleCharts sharing one time cursor.
class ChartsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ChartsPanel(QWidget* parent = nullptr);
  /// Replaces the charts (reuses existing chart widgets when ids match).
  void setCharts(const std::vector<ChartSpec>& specs);
  void setCursor(double percent);
  int count() const { return static_cast<int>(charts_.size()); }
  CycleChart* chart(int i) const { return charts_.at(static_cast<std::size_t>(i)); }
  CycleChart* chart(const QString& id) const;
  /// Shows a message instead of charts (e.g. "No population loaded").
  void setPlaceholder(const QString& text);

 signals:
  void timeClicked(double percent);

 private:
  QGridLayout* grid_ = nullptr;
  std::vector<CycleChart*> charts_;
  QLabel* placeholder_ = nullptr;
  double cursor_ = 0;
};

}  // namespace exo::widgets
