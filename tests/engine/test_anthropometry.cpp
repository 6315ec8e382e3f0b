// Body-segment parameters: Paper I Table 1, the compiled-in tables against shared/data/bsp,
// inertia formula and bad input.
#include "exo/anthropometry.hpp"
#include "exo/error.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace exo;

namespace {

SubjectInfo averageSubject(Sex sex = Sex::Unknown) {
  SubjectInfo s;
  s.id = "Paper I average";
  s.sex = sex;
  s.height = 1.75;
  s.mass = 75;
  return s;
}

const SegmentInertia& seg(const BodyModel& m, SegmentId id) {
  return m.segments[static_cast<int>(id)];
}

// Reads a tab-separated BSP table: first field = segment name (trimmed), then numbers.
std::map<std::string, std::vector<double>> readTable(const std::string& path, int skipLines,
                                                     int firstNumeric) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::map<std::string, std::vector<double>> out;
  std::string line;
  for (int i = 0; i < skipLines; ++i) std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(ss, field, '\t')) f.push_back(field);
    if (f.size() < 3) continue;
    std::string name = f[0];
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    std::vector<double> v;
    for (std::size_t i = static_cast<std::size_t>(firstNumeric); i < f.size(); ++i)
      v.push_back(f[i] == "NaN" ? NAN : std::stod(f[i]));
    out[name] = v;
  }
  return out;
}

}  // namespace

TEST(Anthropometry, PaperITable1DempsterWinter) {
  const SubjectInfo s = averageSubject();
  const SegmentLengths L = segmentLengthsFromHeight(s.height);
  const BodyModel m = buildBodyModel(s, L, BspTable::DempsterWinter);
  for (Side side : {Side::Right, Side::Left}) {
    const auto& th = seg(m, legSegment(side, LegSegment::Thigh));
    const auto& sh = seg(m, legSegment(side, LegSegment::Shank));
    const auto& ft = seg(m, legSegment(side, LegSegment::Foot));
    EXPECT_NEAR(th.mass, 7.5, 1e-9);
    EXPECT_NEAR(sh.mass, 3.4875, 1e-9);
    EXPECT_NEAR(ft.mass, 1.0875, 1e-9);
    EXPECT_NEAR(th.length, 0.42875, 1e-9);
    EXPECT_NEAR(sh.length, 0.4305, 1e-9);
    EXPECT_NEAR(ft.length, 0.266, 1e-9);
    // I = m (rho L)^2 about the flexion axis (Z) with Winter's radius about the COM.
    EXPECT_NEAR(th.inertia(2, 2), 7.5 * std::pow(0.323 * 0.42875, 2), 1e-12);
    EXPECT_NEAR(sh.inertia(2, 2), 3.4875 * std::pow(0.302 * 0.4305, 2), 1e-12);
    EXPECT_NEAR(ft.inertia(2, 2), 1.0875 * std::pow(0.475 * 0.266, 2), 1e-12);
    // COM along -Y at Winter's fraction from the proximal joint.
    EXPECT_NEAR(th.com.y(), -0.433 * 0.42875, 1e-12);
    EXPECT_NEAR(sh.com.y(), -0.433 * 0.4305, 1e-12);
    // Diagonal (principal axes = segment axes), all positive.
    EXPECT_TRUE(th.inertia.isDiagonal(1e-15));
    EXPECT_GT(th.inertia(1, 1), 0);
  }
  // Paper I's thesis table also lists Iz (0.1238 / 0.0490 / 0.0035 kg m^2) that no radius in
  // Winter's table reproduces (they imply rho = 0.300 / 0.275 / 0.213); print the comparison.
  std::printf("Paper I Iz thigh/shank/foot: thesis 0.1238 0.0490 0.0035, ours %.4f %.4f %.4f\n",
              seg(m, SegmentId::RThigh).inertia(2, 2), seg(m, SegmentId::RShank).inertia(2, 2),
              seg(m, SegmentId::RFoot).inertia(2, 2));
  // Pelvis is filled too.
  EXPECT_NEAR(seg(m, SegmentId::Pelvis).mass, 0.142 * 75, 1e-12);
  EXPECT_GT(seg(m, SegmentId::Pelvis).inertia(2, 2), 0);
}

TEST(Anthropometry, DeLevaBySex) {
  for (Sex sex : {Sex::Female, Sex::Male, Sex::Unknown}) {
    const SubjectInfo s = averageSubject(sex);
    const BodyModel m = buildBodyModel(s, segmentLengthsFromHeight(s.height, sex));
    const double f = sex == Sex::Female ? 14.78 : sex == Sex::Male ? 14.16 : 0.5 * (14.78 + 14.16);
    EXPECT_NEAR(seg(m, SegmentId::LThigh).mass, f / 100 * 75, 1e-12);
    const double cm = sex == Sex::Female ? 36.12 : sex == Sex::Male ? 40.95 : 0.5 * (36.12 + 40.95);
    EXPECT_NEAR(seg(m, SegmentId::LThigh).com.y(), -cm / 100 * 0.245 * 1.75, 1e-12);
    const double rl = sex == Sex::Female ? 16.2 : sex == Sex::Male ? 14.9 : 0.5 * (16.2 + 14.9);
    const double m1 = seg(m, SegmentId::LThigh).mass;
    EXPECT_NEAR(seg(m, SegmentId::LThigh).inertia(1, 1), m1 * std::pow(rl / 100 * 0.42875, 2),
                1e-12);
    EXPECT_EQ(m.table, BspTable::DeLeva);
  }
  // Total of the 7 segments is a plausible part of body mass (pelvis + 2 legs ≈ 0.43–0.46).
  const BodyModel m = buildBodyModel(averageSubject(Sex::Male), segmentLengthsFromHeight(1.75));
  double total = 0;
  for (const auto& s : m.segments) total += s.mass;
  EXPECT_NEAR(total / 75, (11.17 + 2 * (14.16 + 4.33 + 1.37)) / 100, 1e-12);
}

TEST(Anthropometry, CompiledTablesMatchSharedData) {
  const std::string dir = std::string(EXO_SHARED_DATA) + "/bsp/";
  const auto winter = readTable(dir + "BSP_DempsterWinter.txt", 1, 2);
  const std::map<BspSegment, std::string> wName = {{BspSegment::Pelvis, "Pelvis"},
                                                   {BspSegment::Thigh, "Thigh"},
                                                   {BspSegment::Shank, "Leg"},
                                                   {BspSegment::Foot, "Foot"}};
  for (const auto& [segment, name] : wName) {
    ASSERT_TRUE(winter.count(name)) << name;
    const auto& v = winter.at(name);  // Mass, CM prox, CM dist, Rg CM, Rg prox, Rg dist
    const BspRow r = bspRow(BspTable::DempsterWinter, segment, Sex::Male);
    EXPECT_DOUBLE_EQ(r.massFraction, v[0]) << name;
    EXPECT_DOUBLE_EQ(r.comFromProximal, v[1]) << name;
    if (!std::isnan(v[3])) {
      EXPECT_DOUBLE_EQ(r.rgZ, v[3]) << name;
      EXPECT_DOUBLE_EQ(r.rgX, v[3]) << name;
    }
  }
  const auto leva = readTable(dir + "BSP_ZdeLeva.txt", 2, 3);
  const std::map<BspSegment, std::string> lName = {{BspSegment::Pelvis, "Pelvis"},
                                                   {BspSegment::Thigh, "Thigh"},
                                                   {BspSegment::Shank, "Shank"},
                                                   {BspSegment::Foot, "Foot"}};
  for (const auto& [segment, name] : lName) {
    ASSERT_TRUE(leva.count(name)) << name;
    const auto& v = leva.at(name);  // mass F M, CM F M, sag F M, trans F M, long F M
    for (int s = 0; s < 2; ++s) {
      const BspRow r = bspRow(BspTable::DeLeva, segment, s == 0 ? Sex::Female : Sex::Male);
      EXPECT_NEAR(r.massFraction, v[0 + s] / 100, 1e-15) << name;
      EXPECT_NEAR(r.comFromProximal, v[2 + s] / 100, 1e-15) << name;
      EXPECT_NEAR(r.rgX, v[4 + s] / 100, 1e-15) << name;
      EXPECT_NEAR(r.rgZ, v[6 + s] / 100, 1e-15) << name;
      EXPECT_NEAR(r.rgY, v[8 + s] / 100, 1e-15) << name;
    }
  }
}

TEST(Anthropometry, BadInputThrows) {
  SubjectInfo s = averageSubject();
  EXPECT_THROW(segmentLengthsFromHeight(175.0), InputError);  // cm, not m
  EXPECT_THROW(segmentLengthsFromHeight(std::nan("")), InputError);
  EXPECT_THROW(segmentLengthsFromHeight(-1), InputError);
  s.mass = std::nan("");
  EXPECT_THROW(buildBodyModel(s, segmentLengthsFromHeight(1.75)), InputError);
  s.mass = 75;
  SegmentLengths L = segmentLengthsFromHeight(1.75);
  L.shank[1] = 0;
  try {
    buildBodyModel(s, L);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("left shank length"), std::string::npos) << e.what();
  }
}
