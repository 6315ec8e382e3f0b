// The project's CSV trial and population layouts (analytic fixtures in tests/data/csv) and the
// loadTrial / detectFormat dispatcher over every text file of shared/data.
#include "exo/error.hpp"
#include "exo/io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {
const std::string kData = std::string(EXO_SHARED_DATA) + "/";
const std::string kTest = std::string(EXO_TEST_DATA) + "/";
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST(CsvTrial, AnalyticFixture) {
  const exo::Trial t = exo::readCsvTrial(kTest + "csv/analytic_trial.csv");
  EXPECT_EQ(t.format, "CSV");
  EXPECT_EQ(t.name, "analytic");
  EXPECT_DOUBLE_EQ(t.markerRate, 100.0);
  EXPECT_EQ(t.frameCount, 51);
  ASSERT_EQ(t.markers.size(), 2u);
  EXPECT_EQ(t.markers[0].label, "R.Heel");
  EXPECT_EQ(t.markers[1].label, "L.Heel");
  for (int i = 0; i < t.frameCount; ++i) {
    const double time = i / 100.0;
    EXPECT_NEAR(t.markers[0].xyz(i, 0), 1.2 * time, 1e-9);  // mm → m
    EXPECT_NEAR(t.markers[0].xyz(i, 2), 0.1, 1e-12);
    if (i == 20) {
      EXPECT_TRUE(std::isnan(t.markers[1].xyz(i, 0)));  // blank cell = missing: all 3 NaN
      EXPECT_TRUE(std::isnan(t.markers[1].xyz(i, 1)));
    } else {
      EXPECT_NEAR(t.markers[1].xyz(i, 0), 1.2 * time - 0.3, 1e-9);
    }
  }
  ASSERT_EQ(t.plates.size(), 1u);
  const exo::ForcePlate& p = t.plates[0];
  EXPECT_EQ(p.name, "FP1");
  ASSERT_EQ(p.corners.size(), 4u);
  EXPECT_NEAR(p.corners[1].x(), 0.6, 1e-12);
  EXPECT_NEAR(p.corners[2].z(), 0.2, 1e-12);
  for (int i = 0; i < t.frameCount; ++i) {
    const double time = i / 100.0;
    const bool load = time >= 0.1 - 1e-9 && time <= 0.4 + 1e-9;
    const double s = load ? std::sin(kPi * (time - 0.1) / 0.3) : 0.0;
    EXPECT_NEAR(p.force(i, 1), 700 * s, 2e-3);
    EXPECT_NEAR(p.force(i, 0), -70 * s, 2e-3);
    EXPECT_NEAR(p.freeMoment(i, 1), 5e-3 * s, 2e-6);  // N·mm → N·m with units=mm
    EXPECT_DOUBLE_EQ(p.freeMoment(i, 0), 0.0);
    if (load) {
      EXPECT_NEAR(p.cop(i, 0), 0.1 + 0.5 * (time - 0.1), 1e-9);
    }
  }
  ASSERT_EQ(t.events.size(), 2u);
  EXPECT_EQ(t.events[0].kind, exo::GaitEvent::Kind::InitialContact);
  EXPECT_EQ(t.events[0].side, exo::Side::Right);
  EXPECT_DOUBLE_EQ(t.events[0].time, 0.10);
  EXPECT_EQ(t.events[1].kind, exo::GaitEvent::Kind::ToeOff);
  EXPECT_EQ(t.events[1].source, "file");
}

TEST(Subjects, PopulationLayout) {
  const auto s = exo::readSubjectsCsv(kTest + "csv/population.csv");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].id, "S01");
  EXPECT_EQ(s[0].sex, exo::Sex::Female);
  EXPECT_DOUBLE_EQ(s[0].height, 1.625);  // cm → m
  EXPECT_DOUBLE_EQ(s[0].mass, 58.2);
  EXPECT_TRUE(std::isnan(s[1].age));
  EXPECT_EQ(s[1].sex, exo::Sex::Male);
  EXPECT_EQ(s[2].sex, exo::Sex::Unknown);
}

TEST(Dispatch, DetectFormatOfEveryTextFile) {
  const std::pair<const char*, const char*> files[] = {
      {"wbds/WBDS27walkO01Cmkr.txt", "WBDS-mkr"},
      {"wbds/WBDS27walkO01Cgrf.txt", "WBDS-grf"},
      {"wbds/WBDS27walkOCang.txt", "WBDS-curves"},
      {"wbds/WBDS42walkOCknt.txt", "WBDS-curves"},
      {"wbds/subjects.csv", "subjects-csv"},
      {"bmclab/walk1.trc", "trc"},
      {"bmclab/walk2.forces", "forces"},
      {"opensim-rajagopal/grf_walk.mot", "mot"},
      {"opensim-rajagopal/grf_walk.xml", "external-loads-xml"},
      {"opensim-rajagopal/static_walk_1.trc", "trc"},
      {"c3d/kt_BTS.c3d", "c3d"},
      {"bmclab/Gait.c3d", "c3d"},
      {"bmclab/WinterTableA1.txt", "winter-2d"}};
  for (const auto& [f, kind] : files) EXPECT_EQ(exo::detectFormat(kData + f), kind) << f;
  EXPECT_EQ(exo::detectFormat(kTest + "csv/analytic_trial.csv"), "csv-trial");
  EXPECT_EQ(exo::detectFormat(kTest + "csv/population.csv"), "subjects-csv");
}

TEST(Dispatch, LoadTrialFindsCompanions) {
  // WBDS mkr alone: its grf beside it is found.
  const exo::Trial w = exo::loadTrial({kData + "wbds/WBDS37walkO01Cmkr.txt"});
  EXPECT_EQ(w.format, "WBDS");
  EXPECT_EQ(w.plates.size(), 5u);
  EXPECT_DOUBLE_EQ(w.plates[0].rate, 100.0);
  // grf alone: its mkr is found; with the subjects table and curves attached.
  const exo::Trial g =
      exo::loadTrial({kData + "wbds/WBDS28walkO01Cgrf.txt", kData + "wbds/subjects.csv",
                      kData + "wbds/WBDS28walkOCknt.txt"});
  EXPECT_EQ(g.frameCount, 332);
  ASSERT_TRUE(g.subject.has_value());
  EXPECT_EQ(g.subject->id, "28");
  EXPECT_DOUBLE_EQ(g.subject->mass, 71.75);
  ASSERT_EQ(g.curves.size(), 1u);
  EXPECT_EQ(g.curves[0].values.rows(), 101);
  // trc: .forces beside it with the same stem.
  const exo::Trial b = exo::loadTrial({kData + "bmclab/walk2.trc"});
  EXPECT_EQ(b.format, "TRC+FORCES");
  EXPECT_EQ(b.plates.size(), 7u);
  // trc + GRF mot: the .xml beside the mot (same stem) names the bodies.
  const exo::Trial o = exo::loadTrial({kData + "opensim-rajagopal/motion_capture_walk.trc",
                                       kData + "opensim-rajagopal/grf_walk.mot"});
  EXPECT_EQ(o.format, "TRC+MOT");
  ASSERT_EQ(o.plates.size(), 2u);
  EXPECT_EQ(o.plates[0].name, "calcn_r");
  EXPECT_EQ(o.plates[1].name, "calcn_l");
  EXPECT_EQ(o.files.size(), 3u);
  // Static trc alone (no companion): markers only.
  const exo::Trial s = exo::loadTrial({kData + "opensim-rajagopal/static_walk_1.trc"});
  EXPECT_TRUE(s.plates.empty());
  // CSV.
  EXPECT_EQ(exo::loadTrial({kTest + "csv/analytic_trial.csv"}).format, "CSV");
  // C3D goes to the C3D reader (exo/c3d.hpp).
  const exo::Trial c = exo::loadTrial({kData + "bmclab/Gait.c3d"});
  EXPECT_EQ(c.format, "C3D");
  EXPECT_EQ(c.frameCount, 487);  // c3d_headers.txt: frames 487, rate 100
  EXPECT_DOUBLE_EQ(c.markerRate, 100.0);
  EXPECT_EQ(c.plates.size(), 2u);
}

TEST(Dispatch, ClearErrors) {
  auto expectError = [](const std::vector<std::string>& files, const std::string& file,
                        const std::string& part) {
    try {
      exo::loadTrial(files);
      ADD_FAILURE() << "no error for " << files[0];
    } catch (const exo::InputError& e) {
      EXPECT_EQ(e.where().file, file);
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError({kData + "bmclab/c3d_missing.txt"}, kData + "bmclab/c3d_missing.txt", "cannot open");
  expectError({kData + "c3d/c3d_headers.txt"}, kData + "c3d/c3d_headers.txt",
              "unknown file format");
  expectError({kData + "wbds/subjects.csv"}, kData + "wbds/subjects.csv", "no trial file");
  expectError({kData + "wbds/WBDS27walkO01Cmkr.txt", kData + "bmclab/walk1.trc"},
              kData + "bmclab/walk1.trc", "different trial formats");
  expectError({kData + "opensim-rajagopal/motion_capture_walk.trc",
               kData + "opensim-rajagopal/grf_walk.xml"},
              kData + "opensim-rajagopal/grf_walk.xml", "needs its GRF .mot");
  expectError({kData + "nonexistent.trc"}, kData + "nonexistent.trc", "cannot open");
  expectError({}, "", "no input file");
  expectError({kData + "bmclab/Gait.c3d", kData + "wbds/subjects.csv"}, kData + "wbds/subjects.csv",
              "takes no other file");
}

TEST(Winter, TableA1) {
  // Independent numbers: 106 data rows (frames 1..106), 8 markers, TIME 0..1.501 s, cm.
  const exo::Trial t = exo::loadTrial({kData + "bmclab/WinterTableA1.txt"});
  EXPECT_EQ(t.format, "WINTER-2D");
  EXPECT_EQ(t.frameCount, 106);
  ASSERT_EQ(t.markers.size(), 8u);
  EXPECT_EQ(t.markers[0].label, "RIB CAGE");
  EXPECT_EQ(t.markers[7].label, "RIGHT TOE");
  EXPECT_NEAR(t.markerRate, 105 / 1.501, 0.005 * 70);
  EXPECT_DOUBLE_EQ(t.markers[1].xyz(0, 0), 0.4494);    // RIGHT HIP X of frame 1 (44.94 cm)
  EXPECT_DOUBLE_EQ(t.markers[7].xyz(105, 1), 0.0452);  // RIGHT TOE Y of frame 106 (4.52 cm)
  EXPECT_DOUBLE_EQ(t.markers[3].xyz(50, 2), 0.0);
}
