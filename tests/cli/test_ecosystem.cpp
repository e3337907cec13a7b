// URDF robots on the command line, batch runs and parameter sweeps, end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

namespace trajkit::test {
namespace {

namespace fs = std::filesystem;

std::string slurpFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json fkJson(const std::string& robot, const std::string& q, const std::string& extra = "") {
  const CommandResult r = runTrajkit("fk " + robot + " --q " + q + " --json" + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

void expectSameT(const nlohmann::json& a, const nlohmann::json& b) {
  ASSERT_EQ(a["T"].size(), 4u);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a["T"][r][c].get<double>(), b["T"][r][c].get<double>(), 1e-12) << r << "," << c;
}

const char* kQ = "0.3,-0.8,1.1,0.4,-0.6,0.9";

}  // namespace

TEST(Ecosystem, UrdfFileIsARobotArgument) {
  expectSameT(fkJson("data/urdf/puma560.urdf", kQ), fkJson("puma560", kQ));
  // --tip-link ends the chain early: the PUMA's first two joints
  const nlohmann::json two = fkJson("data/urdf/puma560.urdf", "0.3,-0.8", " --tip-link upper_arm");
  EXPECT_NEAR(two["T"][2][3].get<double>(), 0.0, 1e-15);  // origin of link 2's frame is on the shoulder
  const CommandResult bad = runTrajkit("fk data/urdf/puma560.urdf --q 0,0 --tip-link nowhere");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("tip_link 'nowhere' is not a link of the model"), std::string::npos) << bad.err;
}

TEST(Ecosystem, ExportAndImportThroughTheCommandLine) {
  const std::string dir = freshDirectory("ecosystem-urdf");
  const CommandResult e = runTrajkit("robots --export-urdf puma560");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("<robot name=\"puma560\">"), std::string::npos);
  EXPECT_NE(e.out.find("<mechanicalReduction>-62.6111</mechanicalReduction>"), std::string::npos);
  EXPECT_NE(e.err.find("warning: puma560: joint1: rotor inertia Jm has no URDF element; dropped"), std::string::npos) << e.err;
  { std::ofstream(dir + "/puma.urdf") << e.out; }
  expectSameT(fkJson(dir + "/puma.urdf", kQ), fkJson("puma560", kQ));
  const CommandResult i = runTrajkit("robots --import " + dir + "/puma.urdf -o " + dir + "/puma.yaml");
  ASSERT_EQ(i.exit_code, 0) << i.err;
  expectSameT(fkJson(dir + "/puma.yaml", kQ), fkJson("puma560", kQ));
  const CommandResult dyn1 = runTrajkit("inverse-dynamics " + dir + "/puma.yaml --q " + std::string(kQ) + " --qd 1,1,1,1,1,1 --qdd 0,0,0,0,0,0 --json");
  const CommandResult dyn2 = runTrajkit("inverse-dynamics data/urdf/puma560.urdf --q " + std::string(kQ) + " --qd 1,1,1,1,1,1 --qdd 0,0,0,0,0,0 --json");
  EXPECT_EQ(dyn1.exit_code, 0) << dyn1.err;
  EXPECT_EQ(dyn2.exit_code, 0) << dyn2.err;
}

TEST(Ecosystem, BatchSolvesInParallelAndSummarises) {
  const std::string dir = freshDirectory("ecosystem-batch");
  const CommandResult r = runTrajkit("batch problems/design/lqr_scalar.yaml problems/kinematics/puma560_fk.yaml "
                                     "tests/cli/bad/design_B_rows.yaml -j 2 --no-plots --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;  // one bad input among them
  EXPECT_NE(r.err.find("3/3 done"), std::string::npos) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurpFile(dir + "/summary.json"));
  ASSERT_EQ(s["problems"].size(), 3u);
  EXPECT_EQ(s["problems"][0]["status"], "ok");
  EXPECT_EQ(s["problems"][0]["kind"], "design.lqr");
  EXPECT_EQ(s["problems"][1]["status"], "ok");
  EXPECT_EQ(s["problems"][2]["status"], "bad_input");
  EXPECT_EQ(s["problems"][2]["exit_code"], 2);
  EXPECT_EQ(s["counts"]["ok"], 2);
  // outputs per problem are trajkit solve's: compare with a direct solve
  const std::string direct = freshDirectory("ecosystem-batch-direct");
  ASSERT_EQ(runTrajkit("solve problems/design/lqr_scalar.yaml --quiet --no-plots --out " + direct).exit_code, 0);
  nlohmann::json a = nlohmann::json::parse(slurpFile(dir + "/lqr_scalar/result.json"));
  nlohmann::json b = nlohmann::json::parse(slurpFile(direct + "/result.json"));
  a.erase("timings");
  b.erase("timings");
  EXPECT_EQ(a, b);
  EXPECT_NE(slurpFile(dir + "/design_B_rows.log").find("error"), std::string::npos);
  const std::string csv = slurpFile(dir + "/summary.csv");
  EXPECT_EQ(csv.rfind("file,name,kind,status,exit_code,seconds", 0), 0u) << csv;
  EXPECT_NE(csv.find(",lqr_scalar,design.lqr,ok,0,"), std::string::npos) << csv;
  // --quiet: nothing on the terminal
  const CommandResult q = runTrajkit("batch problems/design/lqr_scalar.yaml --quiet --out " + dir + "/q");
  EXPECT_EQ(q.exit_code, 0);
  EXPECT_EQ(q.out + q.err, "");
}

TEST(Ecosystem, SweepRunsTheProductOfValues) {
  const std::string dir = freshDirectory("ecosystem-sweep");
  const CommandResult r = runTrajkit("sweep problems/design/lqr_scalar.yaml --set weights.R=1,4 --set system.A=1,2 "
                                     "-j 2 --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurpFile(dir + "/summary.json"));
  ASSERT_EQ(s["problems"].size(), 4u);
  const double R[4] = {1, 1, 4, 4}, A[4] = {1, 2, 1, 2};  // first --set slowest
  for (int k = 0; k < 4; ++k) {
    const nlohmann::json& row = s["problems"][k];
    EXPECT_EQ(row["status"], "ok");
    EXPECT_EQ(row["parameters"]["weights.R"], R[k] == 1 ? "1" : "4");
    EXPECT_EQ(row["parameters"]["system.A"], A[k] == 1 ? "1" : "2");
    // scalar CARE with b = q = 1: K = a + sqrt(a² + 1/r)
    const nlohmann::json res = nlohmann::json::parse(slurpFile(dir + "/" + row["name"].get<std::string>() + "/result.json"));
    EXPECT_NEAR(res["K"][0][0].get<double>(), A[k] + std::sqrt(A[k] * A[k] + 1 / R[k]), 1e-12) << k;
  }
  EXPECT_NE(slurpFile(dir + "/summary.csv").find("weights.R,system.A"), std::string::npos);
}

TEST(Ecosystem, SweepEmitsFilesAndASlurmScript) {
  const std::string dir = freshDirectory("ecosystem-emit");
  const CommandResult r = runTrajkit("sweep problems/design/lqr_scalar.yaml --set weights.R=1,4,9 --emit " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string sbatch = slurpFile(dir + "/sweep.sbatch");
  EXPECT_NE(sbatch.find("#SBATCH --array=1-3"), std::string::npos) << sbatch;
  EXPECT_NE(sbatch.find("solve \"$FILE\""), std::string::npos);
  const std::string list = slurpFile(dir + "/problems.txt");
  EXPECT_EQ(std::count(list.begin(), list.end(), '\n'), 3);
  const std::string out = freshDirectory("ecosystem-emit-out");
  ASSERT_EQ(runTrajkit("solve " + dir + "/lqr_scalar-3.yaml --quiet --no-plots --out " + out).exit_code, 0);
  const nlohmann::json res = nlohmann::json::parse(slurpFile(out + "/result.json"));
  EXPECT_NEAR(res["K"][0][0].get<double>(), 1 + std::sqrt(1 + 1 / 9.0), 1e-12);
}

TEST(Ecosystem, SweepKeepsRelativeFilesOfTheProblem) {
  // puma560_inverse.yaml reads ../../data/trajectories/...csv: the copies must still find it
  const std::string dir = freshDirectory("ecosystem-sweep-paths");
  const CommandResult r = runTrajkit("sweep problems/dynamics/puma560_inverse.yaml --set name=inv_a,inv_b "
                                     "--quiet --no-plots --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err << slurpFile(dir + "/puma560_inverse-1.log");
  const nlohmann::json s = nlohmann::json::parse(slurpFile(dir + "/summary.json"));
  EXPECT_EQ(s["counts"]["ok"], 2);
}

TEST(Ecosystem, SweepBadInput) {
  const CommandResult a = runTrajkit("sweep problems/design/lqr_scalar.yaml --set weights.R --emit /tmp/never");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.err.find("expected key=v1,v2,..."), std::string::npos) << a.err;
  const CommandResult b = runTrajkit("sweep problems/design/lqr_scalar.yaml --set name.x=1 --emit /tmp/never");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("'name' is not a map"), std::string::npos) << b.err;
}

}  // namespace trajkit::test
