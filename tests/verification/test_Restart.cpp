// Restart (issue #3): a run restarted at a write time reaches the same state at endTime as
// a straight run, to round-off; a run killed with SIGKILL leaves only complete time
// folders and restarts from the last of them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include "io/CaseFiles.hpp"
#include "io/TimeNames.hpp"
#include "support/CaseRunner.hpp"

using namespace pfem;
using pfem::test::CaseRunner;

namespace {
void coarseDamBreak(CaseRunner& c, const std::string& endTime) {
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.00714375");  // a/8
  c.setEntry("system/controlDict", "endTime", endTime);
  c.setEntry("system/controlDict", "writeInterval", "0.02");
  c.setEntry("system/controlDict", "startFrom", "latestTime");
}

double largestDifference(const CaseState& a, const CaseState& b) {
  EXPECT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.nodes.id, b.nodes.id);
  EXPECT_EQ(a.timeIndex, b.timeIndex);
  double d = std::abs(a.time - b.time);
  for (std::size_t i = 0; i < std::min(a.nodes.size(), b.nodes.size()); ++i) {
    d = std::max(d, (a.nodes.x[i] - b.nodes.x[i]).norm());
    d = std::max(d, (a.nodes.u[i] - b.nodes.u[i]).norm());
    d = std::max(d, std::abs(a.nodes.p[i] - b.nodes.p[i]) / 1000.0);  // Pa against rho g a
  }
  return d;
}

CaseState finalState(const CaseRunner& c) {
  return readTimeFolder(listTimeFolders(c.dir()).back().path);
}
}  // namespace

namespace {
// Runs the coarse dam break straight to 0.1 and in two legs (to 0.04, then on to 0.1) with
// `extra` appended to system/pfemSolution (and `wallConditions` as constant/wallConditions
// when given); the largest difference of the end states.
double restartDifference(const std::string& extra, const std::string& tag,
                         const std::string& wallConditions = "") {
  CaseRunner straight("damBreak", "-straight" + tag);
  coarseDamBreak(straight, "0.1");
  CaseRunner restarted("damBreak", "-restarted" + tag);
  coarseDamBreak(restarted, "0.04");
  for (CaseRunner* c : {&straight, &restarted}) {
    CaseRunner::write(c->dir() / "system/pfemSolution",
                      CaseRunner::read(c->dir() / "system/pfemSolution") + "\n" + extra + "\n");
    if (!wallConditions.empty())
      CaseRunner::write(c->dir() / "constant/wallConditions", wallConditions);
  }
  EXPECT_EQ(straight.run("blockPfemMesh").exitStatus, 0);
  const auto s = straight.run("pfemFoamLikeSolver");
  EXPECT_EQ(s.exitStatus, 0) << s.output;
  EXPECT_EQ(restarted.run("blockPfemMesh").exitStatus, 0);
  EXPECT_EQ(restarted.run("pfemFoamLikeSolver").exitStatus, 0);
  restarted.setEntry("system/controlDict", "endTime", "0.1");
  const auto r = restarted.run("pfemFoamLikeSolver");
  EXPECT_EQ(r.exitStatus, 0) << r.output;
  const CaseState a = finalState(straight), b = finalState(restarted);
  EXPECT_DOUBLE_EQ(a.time, 0.1);
  return largestDifference(a, b);
}
}  // namespace

TEST(Restart, RestartAtAWriteTimeEqualsAStraightRun) {
  EXPECT_LE(restartDifference("", ""), 1e-12);
}

// The unsymmetric system with KLU (the other factorization path, which keeps its pivots
// from one factorization to the next) restarts exactly too.
TEST(Restart, RestartEqualsAStraightRunWithKluToo) {
  EXPECT_LE(
      restartDifference("stabilization { includeInertia yes; }\nlinear { solver klu; }", "-klu"),
      1e-12);
}

// Slip walls with a threshold: the wall nodes' slip velocity is in the time folder, and a
// node the water reaches after the restart is found as in the straight run (a dry wall node
// has u = 0), so the restart repeats the straight run here too.
TEST(Restart, RestartEqualsAStraightRunWithSlipWalls) {
  EXPECT_LE(restartDifference("", "-slip", "tank { type slip; beta 0.01; tau0 1; }\n"), 1e-12);
}

// A material with an elastic phase (the seismicTrigger slope at h/5, shaken above its yield
// acceleration): the elastic stress is in the time folders and read back, so a run
// restarted at 0.8 s, mid-slide, with elements yielding and reloading, ends where the
// straight run does at 1 s, its elastic stress included, to round-off.
TEST(Restart, RestartEqualsAStraightRunWithAnElasticPhase) {
  CaseRunner straight("seismicTrigger", "-straight-elastic");
  CaseRunner restarted("seismicTrigger", "-restarted-elastic");
  for (CaseRunner* c : {&straight, &restarted}) {
    c->setEntry("system/blockPfemMeshDict", "spacing", "0.02");
    c->setEntry("system/controlDict", "endTime", c == &straight ? "1" : "0.8");
    ASSERT_EQ(c->run("blockPfemMesh").exitStatus, 0);
    const auto r = c->run("pfemFoamLikeSolver");
    ASSERT_EQ(r.exitStatus, 0) << r.output;
  }
  restarted.setEntry("system/controlDict", "endTime", "1");
  const auto r = restarted.run("pfemFoamLikeSolver");
  ASSERT_EQ(r.exitStatus, 0) << r.output;
  EXPECT_NE(r.output.find("start 0.8"), std::string::npos) << r.output;
  const CaseState a = finalState(straight), b = finalState(restarted);
  EXPECT_DOUBLE_EQ(a.time, 1.0);
  EXPECT_LE(largestDifference(a, b), 1e-12);
  ASSERT_EQ(a.nodes.elasticStress.size(), a.nodes.size());
  ASSERT_EQ(b.nodes.elasticStress.size(), b.nodes.size());
  double stress = 0, largest = 0;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      stress =
          std::max(stress, std::abs(a.nodes.elasticStress[i][k] - b.nodes.elasticStress[i][k]));
      largest = std::max(largest, std::abs(a.nodes.elasticStress[i][k]));
    }
  EXPECT_GT(largest, 100.0);  // Pa: the slope carries its weight elastically
  EXPECT_LE(stress, 1e-12 * largest);
}

TEST(Restart, KilledRunLeavesCompleteFoldersAndRestarts) {
  CaseRunner straight("damBreak", "-reference");
  coarseDamBreak(straight, "0.1");
  ASSERT_EQ(straight.run("blockPfemMesh").exitStatus, 0);
  ASSERT_EQ(straight.run("pfemFoamLikeSolver").exitStatus, 0);

  CaseRunner killed("damBreak", "-killed");
  coarseDamBreak(killed, "0.1");
  ASSERT_EQ(killed.run("blockPfemMesh").exitStatus, 0);
  const std::string solver = std::string(PFEM_BIN_DIR) + "/pfemFoamLikeSolver";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    execl(solver.c_str(), solver.c_str(), "-case", killed.dir().c_str(), (char*)nullptr);
    _exit(127);
  }
  // Kill it as soon as it has written its first time folder after 0, mid-run.
  for (int k = 0; k < 20000 && listTimeFolders(killed.dir()).size() < 2; ++k)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);

  // Every time folder the killed run left is complete and readable.
  const auto times = listTimeFolders(killed.dir());
  ASSERT_GE(times.size(), 2u);
  for (const auto& t : times) EXPECT_NO_THROW(readTimeFolder(t.path)) << t.name;
  if (times.back().value < 0.1) {
    const auto r = killed.run("pfemFoamLikeSolver", "-overwrite");
    ASSERT_EQ(r.exitStatus, 0) << r.output;
  }
  EXPECT_LE(largestDifference(finalState(straight), finalState(killed)), 1e-12);
}

// What a killed run leaves behind (issue 12, row 12): a half-written time folder in its
// hidden temporary, a postProcessing file's temporary, and a time folder it had moved aside
// to replace. The next run removes the temporaries, puts the folder moved aside back where
// its replacement never arrived, says so in its log, and then restarts from the latest
// whole folder. The pid 2147483646 is above any pid_max, so no process has it.
TEST(Restart, LeftoversOfAKilledRunAreCleanedUp) {
  namespace fs = std::filesystem;
  pfem::test::CaseRunner c("hydrostaticTank", "-leftovers");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.02");
  c.setEntry("system/controlDict", "endTime", "0.2");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  ASSERT_EQ(c.run("pfemFoamLikeSolver").exitStatus, 0);
  const fs::path dir = c.dir();
  // The kill: 0.2 was being replaced (moved aside, its replacement not yet in place), 0.3
  // half written, and the volume table mid-write.
  fs::rename(dir / "0.2", dir / ".0.2.old-2147483646");
  fs::create_directory(dir / ".0.3.tmp-2147483646");
  pfem::test::CaseRunner::write(dir / ".0.3.tmp-2147483646" / "pfem.vtu", "<VTKFile half");
  pfem::test::CaseRunner::write(dir / "postProcessing/volume/0/.volume.dat.tmp-2147483646", "1 2");
  c.setEntry("system/controlDict", "endTime", "0.3");
  const auto again = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(again.exitStatus, 0) << again.output;
  EXPECT_NE(again.output.find("put .0.2.old-2147483646 back as 0.2"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("removed .0.3.tmp-2147483646, a write of a killed run"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("start 0.2"), std::string::npos) << again.output;
  EXPECT_FALSE(fs::exists(dir / ".0.3.tmp-2147483646"));
  EXPECT_FALSE(fs::exists(dir / "postProcessing/volume/0/.volume.dat.tmp-2147483646"));
  EXPECT_TRUE(fs::exists(dir / "0.3" / "pfem.vtu"));
}

// Issue 12, row 10: killed during its first write, a run leaves postProcessing/<function>/0
// (flushed beside the write) and no folder after 0. Restarted with startFrom latestTime,
// it starts again from 0, replaces those tables (saying so), and ends as a straight run
// does. With startFrom startTime they are still refused without -overwrite.
TEST(Restart, AKillDuringTheFirstWriteDoesNotBlockTheRestart) {
  namespace fs = std::filesystem;
  CaseRunner straight("damBreak", "-straight-firstWrite"), killed("damBreak", "-killed-firstWrite");
  for (CaseRunner* c : {&straight, &killed}) {
    coarseDamBreak(*c, "0.04");
    ASSERT_EQ(c->run("blockPfemMesh").exitStatus, 0);
  }
  ASSERT_EQ(straight.run("pfemFoamLikeSolver").exitStatus, 0);
  // What the kill leaves: the tables of the start, with rows after it, and no later folder.
  fs::create_directories(killed.dir() / "postProcessing/volume/0");
  fs::create_directories(killed.dir() / "postProcessing/front/0");
  CaseRunner::write(killed.dir() / "postProcessing/volume/0/volume.dat", "# time water\n0 1\n");
  CaseRunner::write(killed.dir() / "postProcessing/front/0/front.dat", "# time front\n0.01 9\n");
  killed.setEntry("system/controlDict", "startFrom", "startTime");
  const auto refused = killed.run("pfemFoamLikeSolver");
  EXPECT_NE(refused.exitStatus, 0);
  EXPECT_NE(refused.output.find("results after the start time 0 exist"), std::string::npos)
      << refused.output;
  killed.setEntry("system/controlDict", "startFrom", "latestTime");
  const auto again = killed.run("pfemFoamLikeSolver");
  ASSERT_EQ(again.exitStatus, 0) << again.output;
  EXPECT_NE(again.output.find("replacing postProcessing/front/0, left by a run from 0"),
            std::string::npos)
      << again.output;
  EXPECT_EQ(CaseRunner::read(killed.dir() / "0.04/pfem.vtu"),
            CaseRunner::read(straight.dir() / "0.04/pfem.vtu"));
  EXPECT_EQ(CaseRunner::read(killed.dir() / "postProcessing/front/0/front.dat"),
            CaseRunner::read(straight.dir() / "postProcessing/front/0/front.dat"));
}

// Issue 12, requirement 3: the output schedule does not change the answer. With writeControl
// runTime a write never shortens a step (it is written at the first step that ends at or
// after each write time), so writing every 0.02, 0.01 or 0.005 s gives the same steps, the
// same remeshes and the same nodes; what remains is that each write starts the step solver
// afresh (a new factorization, no extrapolated first guess), as a run restarted from that
// folder does, so that the restart repeats the straight run exactly. That moves each step's
// answer within the nonlinear tolerance (1e-6 of Uref = sqrt(g L) ~ 0.7 m/s, i.e. ~1e-6
// m/s per step): over 0.1 s (~60 steps) positions agree to far below 1e-6 m and velocities
// to 1e-4 m/s, five decades below the flow's 1 m/s. With adjustableRunTime a write shortens
// the step that would cross it, and then the trajectories differ as any two step sequences
// do (doc/theory.md, "The time loop").
TEST(Restart, TheWriteScheduleDoesNotChangeTheStatesWithRunTimeWrites) {
  std::vector<CaseState> ends;
  for (const char* interval : {"0.02", "0.01", "0.005"}) {
    CaseRunner c("damBreak", std::string("-schedule") + interval);
    coarseDamBreak(c, "0.1");
    c.setEntry("system/controlDict", "writeControl", "runTime");
    c.setEntry("system/controlDict", "writeInterval", interval);
    ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
    const auto solver = c.run("pfemFoamLikeSolver");
    ASSERT_EQ(solver.exitStatus, 0) << solver.output;
    ends.push_back(finalState(c));
  }
  for (std::size_t k = 1; k < ends.size(); ++k) {
    const CaseState &a = ends[0], &b = ends[k];
    ASSERT_EQ(a.timeIndex, b.timeIndex);  // the same steps
    ASSERT_EQ(a.nodes.id, b.nodes.id);    // the same remeshes, merges and insertions
    EXPECT_EQ(a.time, b.time);
    double dx = 0, du = 0;
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
      dx = std::max(dx, (a.nodes.x[i] - b.nodes.x[i]).norm());
      du = std::max(du, (a.nodes.u[i] - b.nodes.u[i]).norm());
    }
    std::printf("writes every 0.02 s against schedule %zu: |dx| %.3g m, |du| %.3g m/s\n", k, dx,
                du);
    EXPECT_LT(dx, 1e-6);
    EXPECT_LT(du, 1e-4);
  }
}
