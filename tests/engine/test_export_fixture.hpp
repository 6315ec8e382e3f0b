#pragma once
// Synthetic synergy input with cable tensions for the export tests: S subjects × 101 samples of
// six gait-like cable extensions Δl/H (two harmonics, phase per DOF, subject amplitude, noise)
// and tensions T = max(0, 120 sin(...)) N.
#include "exo/synergy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace exo::testing {

inline SynergyInput exportInput(int subjects = 4, unsigned seed = 5) {
  constexpr double kPi = std::numbers::pi;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.8, 1.2);
  const int m = 101, n = 6;
  SynergyInput in;
  in.variables = SynergyVariables::CableExtensions;
  in.heightNormalized = true;
  const char* names[6] = {"hip R", "knee R", "ankle R", "hip L", "knee L", "ankle L"};
  for (int j = 0; j < n; ++j) in.dofs.push_back({names[j], j % 3, j / 3});
  in.Q.resize(subjects * m, n);
  in.tension.resize(subjects * m, n);
  const double amp[6] = {0.05, 0.02, 0.06, 0.05, 0.02, 0.06};
  const double phase[6] = {0.0, 0.3, 0.2, kPi, kPi + 0.3, kPi + 0.2};
  for (int s = 0; s < subjects; ++s) {
    in.subjectRowStart.push_back(s * m);
    in.subjectIds.push_back(std::to_string(27 + s));
    in.subjectHeights.push_back(1.55 + 0.05 * s);
    in.strideDurations.push_back(1.0 + 0.05 * s);
    const double g = uni(rng);
    for (int i = 0; i < m; ++i) {
      const double p = i / 100.0;
      for (int j = 0; j < n; ++j) {
        in.Q(s * m + i, j) = g * amp[j] * std::sin(2 * kPi * p + phase[j]) +
                             0.3 * amp[j] * std::sin(4 * kPi * p + 0.7 * j) + 0.01 * j +
                             0.002 * gauss(rng);
        in.tension(s * m + i, j) = std::max(0.0, 120 * g * std::sin(2 * kPi * p + phase[j] + 1));
      }
    }
  }
  return in;
}

}  // namespace exo::testing
