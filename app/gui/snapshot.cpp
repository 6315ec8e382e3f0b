#include "snapshot.hpp"

namespace exo::app {

std::vector<widgets::ChartSpec> chartSpecsFor(const PopulationSnapshot& s, int subject) {
  std::vector<widgets::ChartSpec> out;
  out.reserve(s.charts.size());
  for (const CurveGroup& g : s.charts) {
    widgets::ChartSpec spec;
    spec.id = g.id;
    spec.title = g.title;
    spec.yLabel = g.yLabel;
    spec.xLabel = g.xLabel;
    for (const CurveGroup::Entry& e : g.entries) {
      widgets::ChartCurve c;
      c.name = e.name;
      c.color = e.color;
      c.dashed = e.dashed;
      c.mean = e.mean;
      c.sd = e.sd;
      if (subject >= 0 && subject < static_cast<int>(e.perSubject.size()))
        c.subject = e.perSubject[static_cast<std::size_t>(subject)];
      spec.curves.push_back(std::move(c));
    }
    out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace exo::app
