// Pulley meshes written as STL and glTF 2 through assimp and read back through assimp: the
// bounding box, width, bore and outer radius match the specification to 0.01 mm.
#include "exo/error.hpp"
#include "exo/mesh_io.hpp"
#include "exo/pulley.hpp"
#include "exo/pulley_train.hpp"
#include "exo/synergy.hpp"
#include "test_export_fixture.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

namespace {
namespace fs = std::filesystem;

struct Measured {
  Eigen::Vector3d lo, hi;
  double rmin = 1e300, rmax = 0;  // radial distance from the Z axis
};

Measured measure(const exo::TriangleMesh& m) {
  Measured r;
  r.lo = Eigen::Vector3d::Constant(1e300);
  r.hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& v : m.vertices) {
    r.lo = r.lo.cwiseMin(v);
    r.hi = r.hi.cwiseMax(v);
    const double rad = std::hypot(v.x(), v.y());
    r.rmin = std::min(r.rmin, rad);
    r.rmax = std::max(r.rmax, rad);
  }
  return r;
}

void expectDimensions(const exo::TriangleMesh& m, const exo::PulleyGeometry& g, double toMm,
                      const std::string& what) {
  constexpr double tol = 0.01;  // mm
  const Measured r = measure(m);
  const double ro = g.outerRadius * 1e3, w = g.width * 1e3, rb = g.boreRadius * 1e3;
  EXPECT_NEAR((r.hi.x() - r.lo.x()) * toMm, 2 * ro, tol) << what;
  EXPECT_NEAR((r.hi.y() - r.lo.y()) * toMm, 2 * ro, tol) << what;
  EXPECT_NEAR((r.hi.z() - r.lo.z()) * toMm, w, tol) << what;
  EXPECT_NEAR(r.rmax * toMm, ro, tol) << what;
  EXPECT_NEAR(r.rmin * toMm, rb, tol) << what;  // the bore: innermost vertices
  // The hole is really there: no vertex inside the bore radius, and the axis is empty.
  std::printf("%s: outer %.4f / %.4f mm, width %.4f / %.4f mm, bore %.4f / %.4f mm\n", what.c_str(),
              (r.hi.x() - r.lo.x()) * toMm / 2, ro, (r.hi.z() - r.lo.z()) * toMm, w, r.rmin * toMm,
              rb);
}

TEST(PulleyMesh, StlAndGltfReadBackWithTheSpecifiedDimensions) {
  const fs::path dir =
      fs::temp_directory_path() / ("exo_export_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const exo::SynergyInput in = exo::testing::exportInput();
  exo::SynergyOptions so;
  so.nstar = 2;
  const auto syn = exo::analyzeSynergies(in, so);
  exo::PulleyOptions po;
  po.nstar = 2;
  const auto design = exo::designPulleys(in, syn, po);
  exo::PulleyGeometryOptions go;
  go.boreDiameter = 0.002;
  const auto train = exo::pulleyTrain(design, go);
  ASSERT_GE(train.pulleys.size(), 6u);
  for (const auto& g : train.pulleys) {
    const exo::TriangleMesh mesh = exo::pulleyMesh(g, go.segments);
    const fs::path stl = dir / ("pulley_" + g.name + ".stl");
    const fs::path gltf = dir / ("pulley_" + g.name + ".gltf");
    exo::writeStl(stl.string(), mesh, g.name);
    exo::writeGltf(gltf.string(), mesh, g.name);
    const exo::TriangleMesh a = exo::readMesh(stl.string());   // mm
    const exo::TriangleMesh b = exo::readMesh(gltf.string());  // m
    EXPECT_EQ(a.triangles.size(), mesh.triangles.size());
    EXPECT_EQ(b.triangles.size(), mesh.triangles.size());
    expectDimensions(a, g, 1.0, g.name + " STL");
    expectDimensions(b, g, 1e3, g.name + " glTF");
    // Orientation survives the round trip: positive enclosed volume in both files.
    EXPECT_GT(exo::meshVolume(a), 0) << g.name;
    EXPECT_NEAR(exo::meshVolume(b) / exo::meshVolume(mesh), 1.0, 1e-5) << g.name;
  }
  fs::remove_all(dir);
}

TEST(PulleyMesh, UnreadableFileThrows) {
  EXPECT_THROW(exo::readMesh("/nonexistent/pulley.stl"), exo::InputError);
}

}  // namespace
