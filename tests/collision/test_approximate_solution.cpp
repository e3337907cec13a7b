// P10 of spec/80 §S10 (approximate ≠ solved): a stub planner that returns APPROXIMATE_SOLUTION
// with a path maps to no_solution, and no code tests a PlannerStatus as a bool (it converts to
// true for approximate solutions, §S3.7) — a lint over libs/ and apps/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "collision_fixture.hpp"
#include "planner_injection.hpp"

namespace trajkit::test {
namespace {

using namespace collision;
namespace ob = ompl::base;
namespace og = ompl::geometric;

/// solve() adds `path` to the problem definition (as approximate, `difference` from the goal, or
/// as exact) and returns `status`, whatever the termination condition.
class StubPlanner : public ob::Planner {
 public:
  StubPlanner(const ob::SpaceInformationPtr& si, std::vector<VecX> path, bool markApproximate, double difference,
              ob::PlannerStatus::StatusType status)
      : ob::Planner(si, "StubPlanner"), path_(std::move(path)), markApproximate_(markApproximate),
        difference_(difference), status_(status) {
    specs_.approximateSolutions = true;
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    auto p = std::make_shared<og::PathGeometric>(si_);
    ob::State* s = si_->allocState();
    for (const VecX& q : path_) {
      si_->getStateSpace()->copyFromReals(s, std::vector<double>(q.data(), q.data() + q.size()));
      p->append(s);  // copies the state
    }
    si_->freeState(s);
    pdef_->addSolutionPath(p, markApproximate_, markApproximate_ ? difference_ : 0.0, getName());
    return status_;
  }

 private:
  std::vector<VecX> path_;
  bool markApproximate_;
  double difference_;
  ob::PlannerStatus::StatusType status_;
};

/// Scene A from the ready pose to a goal 0.2 rad away in q1 and q2, whose straight segment is
/// free: the stub's path would be accepted and certified if its status were not looked at.
struct StubCase {
  std::unique_ptr<CollisionWorld> world = referenceWorld("shelf");
  PlanRequest request;
  VecX mid, nearGoal;
  StubCase() {
    request.start = readyPose();
    VecX goal = readyPose();
    goal[0] += 0.2;
    goal[1] += 0.2;
    request.goal.q = goal;
    mid = 0.5 * (request.start + goal);
    nearGoal = goal;
    nearGoal[0] -= 0.05;  // 0.05 rad short of the goal
  }
  PlanResult plan(std::vector<VecX> path, bool markApproximate, ob::PlannerStatus::StatusType status) const {
    return planCollisionFreeWith(*world, request, [&](const ob::SpaceInformationPtr& si) {
      return std::make_shared<StubPlanner>(si, path, markApproximate, 0.05, status);
    });
  }
};

TEST(ApproximateSolution, StubPlannerPathIsSolvedWhenExactControlP10) {
  // The control: the same stub reporting EXACT_SOLUTION is accepted, so the path itself is fine.
  const StubCase c;
  const VecX& goal = *c.request.goal.q;
  const PlanResult r = c.plan({c.request.start, c.mid, goal}, false, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.omplName, "StubPlanner");
  EXPECT_TRUE(r.certificate.ok);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), c.request.start);
  EXPECT_EQ(r.path.back(), goal);
}

TEST(ApproximateSolution, ApproximatePathMapsToNoSolutionP10) {
  const StubCase c;
  const PlanResult r = c.plan({c.request.start, c.mid, c.nearGoal}, true, ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(r.status, PlanStatus::NoSolution);
  EXPECT_STREQ(toString(r.status), "no_solution");
  EXPECT_EQ(r.message, "no solution within the time limit (10 s); OMPL's approximate path ends 0.05 rad from the goal");
  EXPECT_EQ(r.omplStatus, "Approximate solution");
  EXPECT_EQ(r.omplStatusCode, static_cast<int>(ob::PlannerStatus::APPROXIMATE_SOLUTION));
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.raw.empty());
  EXPECT_FALSE(r.certificate.ok);
  // The approximate path is reported as such (result.json "approximate"), never as the path.
  ASSERT_EQ(r.approximate.size(), 3u);
  EXPECT_EQ(r.approximate.back(), c.nearGoal);
  EXPECT_EQ(r.approximateDistance, 0.05);
}

TEST(ApproximateSolution, ApproximateStatusWinsOverAPathReachingTheGoalP10) {
  // The status alone decides: a path that reaches the goal under APPROXIMATE_SOLUTION is no path.
  const StubCase c;
  const PlanResult r =
      c.plan({c.request.start, c.mid, *c.request.goal.q}, false, ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(r.status, PlanStatus::NoSolution) << r.message;
  EXPECT_EQ(r.message.rfind("no solution within the time limit", 0), 0u) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.raw.empty());
}

/// file:line of every condition that tests a status as a bool: `if (status)`, `if (!status)`,
/// `while (…Status)` or `if (planner->solve(…))` (comments stripped).
std::vector<std::string> boolStatusTests(const std::string& text, const std::string& file) {
  static const std::regex variable(R"(\b(if|while)\s*\(\s*!?\s*\w*[sS]tatus\s*\))");
  static const std::regex solveCall(R"(\b(if|while)\s*\(\s*!?\s*[\w.:>-]*\bsolve\((?:[^()]|\((?:[^()]|\([^()]*\))*\))*\)\s*\))");
  std::vector<std::string> hits;
  std::istringstream in(text);
  std::string line;
  bool inBlockComment = false;
  for (int number = 1; std::getline(in, line); ++number) {
    std::string code;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (inBlockComment) {
        if (line.compare(i, 2, "*/") == 0) inBlockComment = false, ++i;
      } else if (line.compare(i, 2, "/*") == 0) {
        inBlockComment = true, ++i;
      } else if (line.compare(i, 2, "//") == 0) {
        break;
      } else {
        code += line[i];
      }
    }
    if (std::regex_search(code, variable) || std::regex_search(code, solveCall))
      hits.push_back(file + ":" + std::to_string(number) + ": " + line);
  }
  return hits;
}

TEST(Lint, TheLintFindsBooleanTestsOfAStatusP10) {
  EXPECT_EQ(boolStatusTests("  if (status) return;", "f").size(), 1u);
  EXPECT_EQ(boolStatusTests("  if ( !status ) {", "f").size(), 1u);
  EXPECT_EQ(boolStatusTests("while (!plannerStatus)", "f").size(), 1u);
  EXPECT_EQ(boolStatusTests("if (planner->solve(ob::timedPlannerTerminationCondition(1.0)))", "f").size(), 1u);
  EXPECT_EQ(boolStatusTests("a\n\nif (!ss.solve(5.0)) {", "x.cpp"), std::vector<std::string>{"x.cpp:3: if (!ss.solve(5.0)) {"});
  EXPECT_TRUE(boolStatusTests("if (status == ob::PlannerStatus::EXACT_SOLUTION) {", "f").empty());
  EXPECT_TRUE(boolStatusTests("if (planner->solve(ptc) == ob::PlannerStatus::EXACT_SOLUTION)", "f").empty());
  EXPECT_TRUE(boolStatusTests("bool ok = x;  // never `if (status)`", "f").empty());
  EXPECT_TRUE(boolStatusTests("/* if (status)\n if (!status) */ int y;", "f").empty());
  EXPECT_TRUE(boolStatusTests("if (statusLine.empty())", "f").empty());
}

TEST(Lint, NoBooleanTestOfAPlannerStatusInLibsAndAppsP10) {
  const std::filesystem::path root(TRAJKIT_SOURCE_DIR);
  std::vector<std::string> hits;
  int files = 0;
  for (const char* dir : {"libs", "apps"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cc")) continue;
      std::ifstream f(entry.path());
      const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
      const auto found = boolStatusTests(text, std::filesystem::relative(entry.path(), root).string());
      hits.insert(hits.end(), found.begin(), found.end());
      ++files;
    }
  EXPECT_GT(files, 100);  // the walk reached the sources
  std::string list;
  for (const std::string& h : hits) list += "\n  " + h;
  EXPECT_TRUE(hits.empty()) << "a PlannerStatus is true for APPROXIMATE_SOLUTION (spec/80 §S3.7); compare with "
                               "ob::PlannerStatus::EXACT_SOLUTION instead:" << list;
}

}  // namespace
}  // namespace trajkit::test
