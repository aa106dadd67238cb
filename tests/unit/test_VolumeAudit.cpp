#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "post/VolumeAudit.hpp"

using namespace pfem;

TEST(VolumeAudit, AreaIsSharedByTheParticlesOfEachMaterial) {
  Nodes n;
  n.materialNames = {"water", "mud"};
  n.add(Vector(0, 0), Vector::Zero(), 1, 0, -1, 0, NodeFlag::wall);
  n.add(Vector(1, 0), Vector::Zero(), 1, 1, 0, -1, 0);
  n.add(Vector(0, 1), Vector::Zero(), 1, 2, 1, -1, 0);
  n.add(Vector(1, 1), Vector::Zero(), 1, 3, 1, -1, 0);
  // (0,1,2): area 1/2, one water and one mud particle (the wall node counts for neither);
  // (1,3,2): area 1/2, one water and two mud particles.
  const std::vector<Triangle> t{{0, 1, 2}, {1, 3, 2}};
  const auto a = materialAreas(n, t);
  EXPECT_NEAR(a[0], 0.25 + 0.5 / 3, 1e-15);
  EXPECT_NEAR(a[1], 0.25 + 1.0 / 3, 1e-15);
  EXPECT_NEAR(a[0] + a[1], 1.0, 1e-15);
}

TEST(VolumeAudit, DriftIsRelativeToV0AndWrittenAsColumns) {
  const auto file = std::filesystem::temp_directory_path() / "pfemVolumeAuditTest" / "volume.dat";
  std::filesystem::remove_all(file.parent_path());
  VolumeAudit audit(file, {"water"}, {2.0});
  audit.record(0.1, {2.02});
  audit.record(0.2, {1.99});
  EXPECT_NEAR(audit.maxDrift(0), 0.01, 1e-14);
  EXPECT_NEAR(audit.finalDrift(0), -0.005, 1e-14);
  audit.flush();
  std::ifstream in(file);
  std::string header, comment;
  std::getline(in, comment);
  std::getline(in, header);
  EXPECT_EQ(header, "# time V_water drift_water removed_water");
  double t, v, d, removed;
  in >> t >> v >> d >> removed;
  EXPECT_DOUBLE_EQ(t, 0.1);
  EXPECT_NEAR(d, 0.01, 1e-9);
  EXPECT_EQ(removed, 0.0);
  std::filesystem::remove_all(file.parent_path());
}

// Issue 12, requirement 4: the volume that left the domain leaves the reference the
// correction aims at, is written in its column and kept in the time folder for a restart;
// the drift stays the raw one, from V0.
TEST(VolumeAudit, VolumeThatLeftIsTakenOutOfTheReference) {
  const auto file = std::filesystem::temp_directory_path() / "pfemVolumeAuditLeft" / "volume.dat";
  std::filesystem::remove_all(file.parent_path());
  VolumeAudit audit(file, {"water", "mud"}, {2.0, 1.0});
  audit.removed({0.5, 0.0});
  audit.removed({});  // nothing left in this step
  EXPECT_EQ(audit.reference(), (std::vector<double>{1.5, 1.0}));
  EXPECT_DOUBLE_EQ(audit.removedFraction(0), 0.25);
  audit.record(0.1, {1.5, 1.0});
  EXPECT_NEAR(audit.finalDrift(0), -0.25, 1e-15);  // raw: what left shows in the drift
  CaseState state;
  audit.save(state);
  VolumeAudit restarted(file, {"water", "mud"}, {9.0, 9.0});
  restarted.restore(state);
  EXPECT_EQ(restarted.reference(), audit.reference());
  EXPECT_EQ(state.solverState.count("removedVolume.mud"), 0u);  // nothing left: no key
  std::filesystem::remove_all(file.parent_path());
}

#include "post/CentreOfMass.hpp"

TEST(CentreOfMass, IsTheAreaWeightedCentroidOfTheMaterial) {
  Nodes n;
  n.materialNames = {"water"};
  // A 2 x 1 rectangle on a wall: centroid (1, 0.5) whatever the triangles' shapes.
  n.add(Vector(0, 0), Vector::Zero(), 1, 0, -1, 0, NodeFlag::wall);
  n.add(Vector(2, 0), Vector::Zero(), 1, 1, -1, 0, NodeFlag::wall);
  n.add(Vector(2, 1), Vector::Zero(), 1, 2, 0, -1, 0);
  n.add(Vector(0, 1), Vector::Zero(), 1, 3, 0, -1, 0);
  n.add(Vector(0.5, 1), Vector::Zero(), 1, 4, 0, -1, 0);
  const std::vector<Triangle> t{{0, 1, 4}, {1, 2, 4}, {0, 4, 3}};
  const Vector c = centreOfMass(n, t, 0);
  EXPECT_NEAR(c.x(), 1.0, 1e-14);
  EXPECT_NEAR(c.y(), 0.5, 1e-14);
  EXPECT_TRUE(std::isnan(centreOfMass(n, {}, 0).x()));
}

TEST(VolumeAudit, RestartKeepsTheInitialVolumeOfTheFirstTime) {
  const auto folder = std::filesystem::temp_directory_path() / "pfemVolumeAuditRestart";
  std::filesystem::remove_all(folder);
  CaseState state;
  {
    VolumeAudit first(folder / "0" / "volume.dat", {"water", "mud"}, {2.0, 1.0});
    first.save(state);
  }
  EXPECT_EQ(state.solverState.at("initialVolume.water"), 2.0);
  EXPECT_EQ(state.solverState.at("initialVolume.mud"), 1.0);
  // The restarted run measured other volumes at its start; V0 stays the first time's.
  VolumeAudit restarted(folder / "1" / "volume.dat", {"water", "mud"}, {1.9, 1.1});
  restarted.restore(state);
  EXPECT_EQ(restarted.initial(), (std::vector<double>{2.0, 1.0}));
  restarted.record(1.5, {2.2, 1.0});
  EXPECT_NEAR(restarted.finalDrift(0), 0.1, 1e-14);
  // A material the folder has no V0 for keeps the one measured at the start.
  state.solverState.erase("initialVolume.mud");
  VolumeAudit partly(folder / "2" / "volume.dat", {"water", "mud"}, {1.9, 1.1});
  partly.restore(state);
  EXPECT_EQ(partly.initial(), (std::vector<double>{2.0, 1.1}));
  std::filesystem::remove_all(folder);
}
