// pfemPostProcess runs the solver's own function objects over the written time folders
// (tutorials/damBreak, coarse and short): at each written time it gives exactly the value
// the solver recorded after that step, since both evaluate the same code on the same state.
#include <gtest/gtest.h>

#include <map>

#include "support/CaseRunner.hpp"

using pfem::test::CaseRunner;

TEST(PfemPostProcess, GivesTheSolversValuesAtTheWrittenTimes) {
  CaseRunner c("damBreak");
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.00714375");  // a/8 keeps it quick
  c.setEntry("system/controlDict", "endTime", "0.05");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output;

  const auto post = c.run("pfemPostProcess", "-time 0.01:");
  ASSERT_EQ(post.exitStatus, 0) << post.output;
  std::map<double, double> during;  // the solver's front after every step
  for (const auto& row : CaseRunner::table(c.dir() / "postProcessing/front/0/front.dat"))
    during[row.at(0)] = row.at(1);
  const auto after = CaseRunner::table(c.dir() / "postProcessing/front/0.01/front.dat");
  ASSERT_EQ(after.size(), 5u);  // 0.01 ... 0.05
  for (const auto& row : after) {
    ASSERT_TRUE(during.count(row.at(0))) << "no solver row at t = " << row.at(0);
    EXPECT_EQ(row.at(1), during[row.at(0)]) << "t = " << row.at(0);
  }

  // Results are not replaced unless asked, and a selection that matches nothing is an error.
  const auto again = c.run("pfemPostProcess", "-time 0.01:");
  EXPECT_EQ(again.exitStatus, 1);
  EXPECT_NE(again.output.find("-overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(c.run("pfemPostProcess", "-time 0.01: -overwrite").exitStatus, 0);
  const auto none = c.run("pfemPostProcess", "-time 7");
  EXPECT_EQ(none.exitStatus, 1);
  EXPECT_NE(none.output.find("selects none"), std::string::npos) << none.output;
  // ... and says which times the case has, so that the range can be put right.
  EXPECT_NE(none.output.find("within the case's times, 0 to "), std::string::npos) << none.output;
  const auto probe = c.run("probeRunup", "-time 7");
  EXPECT_EQ(probe.exitStatus, 1);
  EXPECT_NE(probe.output.find("within the case's times, 0 to "), std::string::npos) << probe.output;
}
