// .trc, BMClab .forces, OpenSim .mot/.sto + ExternalLoads .xml against the real files in
// shared/data (read in place). Header numbers are parsed independently here.
#include "exo/error.hpp"
#include "exo/io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kData = std::string(EXO_SHARED_DATA) + "/";

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    out.push_back(l);
  }
  return out;
}
std::vector<std::string> words(const std::string& s) {
  std::stringstream ss(s);
  std::vector<std::string> w;
  std::string x;
  while (ss >> x) w.push_back(x);
  return w;
}

struct TrcHeader {
  double rate;
  int frames, markers;
  std::string units;
  std::vector<std::string> labels;
};
TrcHeader trcHeader(const std::string& path) {
  const auto L = lines(path);
  const auto k = words(L[1]), v = words(L[2]);
  TrcHeader h{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i] == "DataRate") h.rate = std::atof(v[i].c_str());
    if (k[i] == "NumFrames") h.frames = std::atoi(v[i].c_str());
    if (k[i] == "NumMarkers") h.markers = std::atoi(v[i].c_str());
    if (k[i] == "Units") h.units = v[i];
  }
  const auto w = words(L[3]);
  h.labels.assign(w.begin() + 2, w.end());
  return h;
}

bool hasWarning(const exo::Trial& t, const std::string& part) {
  for (const auto& w : t.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

/// Mean Z of the markers of one side, over all frames.
double sideZ(const exo::Trial& t, char side) {
  double s = 0;
  long n = 0;
  for (const auto& m : t.markers) {
    if (m.label.size() < 3 || m.label[0] != side || m.label[1] != '.') continue;
    for (int r = 0; r < m.xyz.rows(); ++r)
      if (std::isfinite(m.xyz(r, 2))) s += m.xyz(r, 2), ++n;
  }
  return s / static_cast<double>(n);
}

/// Nearest foot marker (horizontal distance) to `p` at marker frame f, over markers whose
/// label contains one of the names.
double nearestFoot(const exo::Trial& t, int f, const exo::Vec3& p, std::string& which) {
  double best = 1e9;
  for (const auto& m : t.markers) {
    const bool foot =
        m.label.find("Heel") != std::string::npos || m.label.find("MT") != std::string::npos ||
        m.label.find("Toe") != std::string::npos || m.label.find("Ankle") != std::string::npos;
    if (!foot || !std::isfinite(m.xyz(f, 0))) continue;
    const double d = std::hypot(m.xyz(f, 0) - p.x(), m.xyz(f, 2) - p.z());
    if (d < best) best = d, which = m.label;
  }
  return best;
}

}  // namespace

TEST(Trc, EveryTrcMatchesItsHeader) {
  for (const char* f :
       {"bmclab/walk1.trc", "bmclab/walk2.trc", "opensim-rajagopal/motion_capture_walk.trc",
        "opensim-rajagopal/static_walk_1.trc"}) {
    SCOPED_TRACE(f);
    const TrcHeader h = trcHeader(kData + f);
    const exo::Trial t = exo::readTrc(kData + f);
    EXPECT_EQ(t.format, "TRC");
    EXPECT_DOUBLE_EQ(t.markerRate, h.rate);
    EXPECT_EQ(t.frameCount, h.frames);
    EXPECT_EQ(h.units, "mm");
    // Markers: every label of the header that has data (walk2 names 27 empty virtual markers
    // beyond its NumMarkers=28).
    EXPECT_EQ(static_cast<int>(t.markers.size()), h.markers);
    int rows = 0;
    const auto all = lines(kData + f);
    for (std::size_t i = 5; i < all.size(); ++i)
      rows += (!all[i].empty() && std::isdigit(static_cast<unsigned char>(all[i][0]))) ? 1 : 0;
    EXPECT_EQ(rows, h.frames);
    // ISB after import: right-side markers at +Z (mean over the trial).
    EXPECT_GT(sideZ(t, 'R'), sideZ(t, 'L') + 0.1);
  }
}

TEST(Trc, ValuesLabelsAndAxisDecisions) {
  const auto L = lines(kData + "opensim-rajagopal/motion_capture_walk.trc");
  const exo::Trial t = exo::readTrc(kData + "opensim-rajagopal/motion_capture_walk.trc");
  // Walks toward +X in the file, right at +Z: unchanged. First sample of R.Shoulder in m.
  EXPECT_TRUE(t.warnings.empty());
  const auto w = words(L[6]);
  EXPECT_EQ(t.markers[0].label, "R.Shoulder");
  EXPECT_DOUBLE_EQ(t.markers[0].xyz(0, 0), std::atof(w[2].c_str()) * 1e-3);
  EXPECT_DOUBLE_EQ(t.markers[0].xyz(0, 2), std::atof(w[4].c_str()) * 1e-3);
  EXPECT_DOUBLE_EQ(t.startTime, 0.0);

  // walk1: markers labelled R lie at -Z in a frame whose plates sit exactly where walk2's do:
  // the labels are swapped, the geometry kept.
  const exo::Trial w1 = exo::readTrc(kData + "bmclab/walk1.trc");
  EXPECT_TRUE(hasWarning(w1, "R/L labels swapped"));
  const exo::Trial w2 = exo::readTrc(kData + "bmclab/walk2.trc");
  EXPECT_FALSE(hasWarning(w2, "axes:"));
  EXPECT_TRUE(hasWarning(w2, "NumMarkers=28"));
  const auto L1 = lines(kData + "bmclab/walk1.trc");
  const auto w1row = words(L1[6]);  // file R.ASIS is the first marker: now named L.ASIS
  ASSERT_NE(w1.marker("L.ASIS"), nullptr);
  EXPECT_DOUBLE_EQ(w1.marker("L.ASIS")->xyz(0, 2), std::atof(w1row[4].c_str()) * 1e-3);

  // Static trial facing +Z in the file: turned 90° about Y (x' = z, z' = -x).
  const exo::Trial st = exo::readTrc(kData + "opensim-rajagopal/static_walk_1.trc");
  EXPECT_TRUE(hasWarning(st, "turned 90 deg"));
  const auto Ls = lines(kData + "opensim-rajagopal/static_walk_1.trc");
  const auto ws = words(Ls[6]);
  EXPECT_DOUBLE_EQ(st.markers[0].xyz(0, 0), std::atof(ws[4].c_str()) * 1e-3);
  EXPECT_DOUBLE_EQ(st.markers[0].xyz(0, 2), -std::atof(ws[2].c_str()) * 1e-3);
  const exo::Marker *ra = st.marker("R.ASIS"), *rp = st.marker("R.PSIS");
  ASSERT_TRUE(ra && rp);
  EXPECT_GT(ra->xyz(0, 0), rp->xyz(0, 0) + 0.1);  // faces +X now
}

TEST(BmclabForces, HeaderCountsPlatesAndCop) {
  for (const char* stem : {"bmclab/walk1", "bmclab/walk2"}) {
    SCOPED_TRACE(stem);
    const auto L = lines(kData + stem + ".forces");
    int plates = 0, samples = 0;
    double rate = 0;
    for (const auto& l : L) {
      if (l.rfind("NumberOfForcePlates=", 0) == 0) plates = std::atoi(l.c_str() + 20);
      if (l.rfind("SampleRate=", 0) == 0) rate = std::atof(l.c_str() + 11);
      if (l.rfind("NumberOfSamples=", 0) == 0) samples = std::atoi(l.c_str() + 16);
    }
    ASSERT_EQ(plates, 7);
    ASSERT_DOUBLE_EQ(rate, 450.0);
    exo::Trial t = exo::readTrc(kData + stem + ".trc");
    exo::readBmclabForces(kData + stem + ".forces", t);
    EXPECT_EQ(t.format, "TRC+FORCES");
    ASSERT_EQ(static_cast<int>(t.plates.size()), plates);
    int loadedPlates = 0;
    for (const auto& p : t.plates) {
      EXPECT_DOUBLE_EQ(p.rate, rate);
      EXPECT_EQ(p.force.rows(), samples);
      ASSERT_EQ(p.corners.size(), 4u);
      // The plate centre is the COP reported while unloaded (first data row).
      const exo::Vec3 c = (p.corners[0] + p.corners[2]) / 2;
      EXPECT_NEAR(c.x(), p.cop(0, 0), 1e-12);
      EXPECT_NEAR(c.z(), p.cop(0, 2), 1e-12);
      int loaded = 0;
      for (int r = 0; r < p.force.rows(); ++r) {
        if (p.force(r, 1) <= 20.0) continue;
        ++loaded;
        ASSERT_GT(p.force(r, 1), 0.0);
        ASSERT_LE(std::abs(p.cop(r, 0) - c.x()), 0.30 + 1e-9) << p.name << " row " << r;
        ASSERT_LE(std::abs(p.cop(r, 2) - c.z()), 0.20 + 1e-9) << p.name << " row " << r;
        ASSERT_LT(std::abs(p.freeMoment(r, 1)), 25.0) << p.name << " row " << r;  // N·m after N·mm
        // A foot marker lies within 0.25 m of the COP at that instant (time alignment + frame).
        const int f =
            static_cast<int>(std::lround((p.startTime + r / p.rate - t.startTime) * t.markerRate));
        if (f >= t.frameCount || r % 15) continue;
        std::string which;
        EXPECT_LT(nearestFoot(t, f, p.cop.row(r).transpose(), which), 0.25)
            << p.name << " row " << r;
      }
      loadedPlates += loaded > 0;
    }
    EXPECT_EQ(loadedPlates, 4);  // plates 3-6 (MANIFEST-style check by inspect output)
  }
}

TEST(OpenSim, MotStoHeaderAndXml) {
  const std::string mot = kData + "opensim-rajagopal/grf_walk.mot";
  const auto L = lines(mot);
  int nRows = 0, nCols = 0;
  for (const auto& l : L) {
    if (l.rfind("nRows=", 0) == 0) nRows = std::atoi(l.c_str() + 6);
    if (l.rfind("nColumns=", 0) == 0) nCols = std::atoi(l.c_str() + 9);
  }
  const exo::CurveTable c = exo::readMotSto(mot);
  EXPECT_EQ(c.abscissa.size(), nRows);
  EXPECT_EQ(static_cast<int>(c.columns.size()) + 1, nCols);
  EXPECT_FALSE(c.inDegrees);
  EXPECT_EQ(c.columns[0], "ground_force_r_vx");
  EXPECT_NEAR((nRows - 1) / (c.abscissa(nRows - 1) - c.abscissa(0)), 2000.0, 1e-6);

  const auto loads = exo::readExternalLoadsXml(kData + "opensim-rajagopal/grf_walk.xml");
  ASSERT_EQ(loads.size(), 2u);
  EXPECT_EQ(loads[0].name, "Right_GRF");
  EXPECT_EQ(loads[0].appliedToBody, "calcn_r");
  EXPECT_EQ(loads[0].forceIdentifier, "ground_force_r_v");
  EXPECT_EQ(loads[0].pointIdentifier, "ground_force_r_p");
  EXPECT_EQ(loads[0].torqueIdentifier, "ground_torque_r_");
  EXPECT_EQ(loads[1].appliedToBody, "calcn_l");
  // Column inference gives the same identifiers.
  const auto inferred = exo::externalLoadsFromColumns(c);
  ASSERT_EQ(inferred.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(inferred[i].appliedToBody, loads[i].appliedToBody);
    EXPECT_EQ(inferred[i].forceIdentifier, loads[i].forceIdentifier);
    EXPECT_EQ(inferred[i].pointIdentifier, loads[i].pointIdentifier);
    EXPECT_EQ(inferred[i].torqueIdentifier, loads[i].torqueIdentifier);
  }
}

TEST(OpenSim, GroundReactionsOnTheRightFoot) {
  exo::Trial t = exo::readTrc(kData + "opensim-rajagopal/motion_capture_walk.trc");
  const exo::CurveTable c = exo::readMotSto(kData + "opensim-rajagopal/grf_walk.mot");
  exo::addGroundReactionsFromMot(
      c, exo::readExternalLoadsXml(kData + "opensim-rajagopal/grf_walk.xml"), t);
  EXPECT_EQ(t.format, "TRC+MOT");
  ASSERT_EQ(t.plates.size(), 2u);
  for (const auto& p : t.plates) {
    SCOPED_TRACE(p.name);
    EXPECT_DOUBLE_EQ(p.rate, 2000.0);
    const char side = p.name == "calcn_r" ? 'R' : 'L';
    // COP range over the loaded rows of the file (independently: the mot values).
    int loaded = 0, near = 0;
    for (int r = 0; r < p.force.rows(); ++r) {
      if (p.force(r, 1) <= 20.0) continue;
      ++loaded;
      ASSERT_GT(p.force(r, 1), 0.0);
      ASSERT_NEAR(p.cop(r, 1), 0.0, 1e-9);
      ASSERT_LT(std::abs(p.freeMoment(r, 1)), 25.0);
      ASSERT_NEAR(
          p.force(r, 1),
          c.values(r, c.column(std::string("ground_force_") + (side == 'R' ? "r" : "l") + "_vy")),
          1e-12);
      if (r % 20) continue;
      const int f = static_cast<int>(std::lround((p.startTime + r / p.rate) * t.markerRate));
      if (f >= t.frameCount) continue;
      std::string which;
      const double d = nearestFoot(t, f, p.cop.row(r).transpose(), which);
      EXPECT_LT(d, 0.25) << "row " << r;
      near += which[0] == side;
    }
    EXPECT_GT(loaded, 1000);
    // The nearest foot marker is on the load's own side.
    EXPECT_GT(near, loaded / 20 * 9 / 10);
  }
}
