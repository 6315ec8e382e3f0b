// The average subject of Paper I (Table 1), its eq 16 segment angles and the modelled COP.
#include "exo/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace exo {

PaperISubject paperIAverageSubject(double height, double mass) {
  PaperISubject s;
  s.height = height;
  s.mass = mass;
  // [foot, shank, thigh]
  s.segmentMass = {0.0145 * mass, 0.0465 * mass, 0.100 * mass};
  s.segmentLength = {0.152 * height, 0.246 * height, 0.245 * height};
  s.comFraction = {0.5, 0.433, 0.433};
  s.thoraxMass = 0.216 * mass;
  // Table 1 prints Iz for 1.75 m / 75 kg; other subjects scale with m L².
  const std::array<double, 3> table{0.0035, 0.0490, 0.1238};
  const double scale = (mass / 75.0) * (height / 1.75) * (height / 1.75);
  for (int j = 0; j < 3; ++j) s.Iz[j] = table[j] * scale;
  return s;
}

std::array<double, 3> paperISegmentAngles(double A, double B, double C) {
  constexpr double pi = std::numbers::pi;
  return {A - B + C + pi, -B + C + pi / 2, C + pi / 2};
}

double modelledCopFraction(double f) {
  f = std::clamp(f, 0.0, 1.0);
  constexpr std::array<double, 4> t{0.0, 0.15, 0.60, 1.0};
  constexpr std::array<double, 4> x{0.08, 0.30, 0.65, 0.95};
  for (int k = 0; k < 3; ++k)
    if (f <= t[k + 1]) return x[k] + (x[k + 1] - x[k]) * (f - t[k]) / (t[k + 1] - t[k]);
  return x[3];
}

}  // namespace exo
