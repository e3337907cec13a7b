// The trajkit command line end to end: quick commands, --help, --version, exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace trajkit::test {
namespace {

nlohmann::json jsonOf(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// spec/80 §S10 P12 through the problem file: a robot file's `limits: {continuous: true}` joint is
// planned in SO(2) and unwrapped, so the trajectory crosses ±π the short way, monotonically.
TEST(Cli, ContinuousJointIsUnwrappedInTheTrajectoryP12) {
  const std::string out = freshDirectory("planar_continuous");
  const CommandResult r = runTrajkit("solve problems/collision/planar_continuous.yaml --quiet --no-plots --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/trajectory.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("t,q1,q2,", 0), 0u) << line;
  std::vector<double> q1;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');  // t
    std::getline(ss, cell, ',');
    q1.push_back(std::stod(cell));
  }
  ASSERT_GE(q1.size(), 10u);
  EXPECT_DOUBLE_EQ(q1.front(), -3.0);
  EXPECT_NEAR(q1.back(), 3.0 - 2 * M_PI, 1e-9);
  double variation = 0;
  for (std::size_t k = 0; k + 1 < q1.size(); ++k) {
    EXPECT_LE(q1[k + 1], q1[k] + 1e-12) << "not monotone at sample " << k;
    variation += std::abs(q1[k + 1] - q1[k]);
  }
  EXPECT_NEAR(variation, 2 * M_PI - 6, 1e-9);  // 0.283185
}

TEST(Cli, VersionAndHelp) {
  const CommandResult v = runTrajkit("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("trajkit ", 0), 0u) << v.out;
  for (const char* sub : {"solve", "check", "kinds", "robots", "fk", "jacobian", "ik", "joint-rates", "inverse-dynamics",
                          "inertia", "forward-dynamics", "floating-dynamics"}) {
    const CommandResult h = runTrajkit(std::string(sub) + " --help");
    EXPECT_EQ(h.exit_code, 0) << sub;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << sub << ": " << h.out;
  }
}

TEST(Cli, NoSubcommandOrBadOptionIsBadInput) {
  EXPECT_EQ(runTrajkit("").exit_code, 2);
  EXPECT_EQ(runTrajkit("fk puma560 --q 1,2,3,4,5,6 --bogus").exit_code, 2);
}

TEST(Cli, FloatingDynamicsOfTheSpaceRobotAtS2) {
  // spec/60 §3, state S2 (values to 10 significant digits)
  const nlohmann::json j = jsonOf(runTrajkit("floating-dynamics space_robot --q 0.3,-0.7,1.2 --qd 0.5,-1.0,2.0 --json"));
  ASSERT_EQ(j["M"].size(), 3u);
  EXPECT_NEAR(j["M"][0][0].get<double>(), 23.79743048, 5e-9);
  EXPECT_NEAR(j["M"][0][1].get<double>(), 8.448811806, 1e-9);
  EXPECT_NEAR(j["M"][1][2].get<double>(), 1.437841245, 1e-9);
  EXPECT_NEAR(j["M"][2][1].get<double>(), 1.437841245, 1e-9);
  EXPECT_NEAR(j["C"][0].get<double>(), -2.438411374, 1e-9);
  EXPECT_NEAR(j["C"][1].get<double>(), -3.506539839, 1e-9);
  EXPECT_NEAR(j["C"][2].get<double>(), 0.3048014218, 1e-9);
  EXPECT_NEAR(j["T"].get<double>(), 3.355247242, 1e-9);
  EXPECT_NEAR(j["momentum"].get<double>(), 8.878066510, 1e-9);
  EXPECT_NEAR(j["ee"][0].get<double>(), 2.075917865, 1e-9);
  EXPECT_NEAR(j["ee"][1].get<double>(), 0.9708081233, 1e-9);
  EXPECT_FALSE(j.contains("qdd"));
}

TEST(Cli, FloatingDynamicsForwardDynamicsAtS1) {
  const nlohmann::json j = jsonOf(runTrajkit("floating-dynamics space_robot --q 0,0,0 --qd 0.1,0.2,0.3 --u 1,-0.5 --json"));
  EXPECT_NEAR(j["qdd"][0].get<double>(), -0.3692153439, 1e-9);
  EXPECT_NEAR(j["qdd"][1].get<double>(), 1.937747048, 1e-9);
  EXPECT_NEAR(j["qdd"][2].get<double>(), -3.866464784, 1e-9);
}

TEST(Cli, FloatingDynamicsBadInput) {
  CommandResult r = runTrajkit("floating-dynamics space_robot --q 0,0 --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--q"), std::string::npos) << r.err;
  r = runTrajkit("floating-dynamics space_robot --q 0,0,0 --u 1,2,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--u"), std::string::npos) << r.err;
  r = runTrajkit("floating-dynamics puma560 --q 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("serial-chain"), std::string::npos) << r.err;
  r = runTrajkit("inertia space_robot --q 0,0,0");  // the serial commands say where it belongs
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("floating-base robot"), std::string::npos) << r.err;
}

TEST(Cli, RobotsListsTheCatalogue) {
  const nlohmann::json j = jsonOf(runTrajkit("robots --json"));
  bool puma = false;
  for (const auto& r : j["robots"]) puma = puma || (r["name"] == "puma560" && r["dof"] == 6);
  EXPECT_TRUE(puma);
  bool space = false;
  for (const auto& r : j["robots"]) space = space || (r["name"] == "space_robot" && r["dof"] == 3 && r["type"] == "floating_base");
  EXPECT_TRUE(space);
}

TEST(Cli, FkOfPuma560AtZero) {
  // q = 0: the frames line up (R = I) and p = (a2 + a3, −d3, d4).
  const nlohmann::json j = jsonOf(runTrajkit("fk puma560 --q 0,0,0,0,0,0 --json"));
  const double expected[4][4] = {{1, 0, 0, 0.4521}, {0, 1, 0, -0.15005}, {0, 0, 1, 0.4318}, {0, 0, 0, 1}};
  ASSERT_EQ(j["T"].size(), 4u);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(j["T"][r][c].get<double>(), expected[r][c], 1e-12) << r << "," << c;
}

TEST(Cli, FkDegreesEqualRadians) {
  const nlohmann::json a = jsonOf(runTrajkit("fk puma560 --q 30,-45,60,20,50,-30 --deg --json"));
  const double d = M_PI / 180;
  char q[256];
  std::snprintf(q, sizeof q, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", 30 * d, -45 * d, 60 * d, 20 * d, 50 * d, -30 * d);
  const nlohmann::json b = jsonOf(runTrajkit(std::string("fk puma560 --q ") + q + " --json"));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a["T"][r][c].get<double>(), b["T"][r][c].get<double>(), 1e-15);
}

TEST(Cli, DynamicsCommandsReproduceExample32) {
  // spec/20 §7.4: planar 2-DOF arm at q = (0.3, 0.6), qd = (1, -0.5), qdd = (0.2, 0.4).
  const nlohmann::json tau = jsonOf(runTrajkit("inverse-dynamics planar2r --q 0.3,0.6 --qd 1,-0.5 --qdd 0.2,0.4 --json"));
  EXPECT_NEAR(tau["tau"][0].get<double>(), 28.3826738772, 1e-9);
  EXPECT_NEAR(tau["tau"][1].get<double>(), 4.30062203107, 1e-9);
  const nlohmann::json M = jsonOf(runTrajkit("inertia planar2r --q 0.3,0.6 --json"));
  EXPECT_NEAR(M["M"][0][0].get<double>(), 3.53040273789, 1e-10);
  EXPECT_NEAR(M["M"][0][1].get<double>(), 0.835201368946, 1e-10);
  EXPECT_NEAR(M["M"][1][0].get<double>(), 0.835201368946, 1e-10);
  EXPECT_NEAR(M["M"][1][1].get<double>(), 0.34, 1e-12);
  // Forward dynamics inverts inverse dynamics.
  const nlohmann::json qdd = jsonOf(runTrajkit("forward-dynamics planar2r --q 0.3,0.6 --qd 1,-0.5 --tau 28.3826738772,4.30062203107 --json"));
  EXPECT_NEAR(qdd["qdd"][0].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(qdd["qdd"][1].get<double>(), 0.4, 1e-9);
}

TEST(Cli, DynamicsTermSwitches) {
  // At rest gravity is all there is; without it the torque is zero.
  const nlohmann::json off = jsonOf(runTrajkit("inverse-dynamics puma560 --q 0,-0.5,1,0,0.3,0 --no-gravity --json"));
  for (const auto& t : off["tau"]) EXPECT_EQ(t.get<double>(), 0.0);
  const nlohmann::json on = jsonOf(runTrajkit("inverse-dynamics puma560 --q 0,-0.5,1,0,0.3,0 --json"));
  EXPECT_GT(std::abs(on["tau"][1].get<double>()), 10.0);
  // Armature adds G²Jm = 107.815² · 200e-6 = 2.3248 kg m² on the diagonal of joint 2.
  const nlohmann::json with = jsonOf(runTrajkit("inertia puma560 --q 0,-0.5,1,0,0.3,0 --json"));
  const nlohmann::json without = jsonOf(runTrajkit("inertia puma560 --q 0,-0.5,1,0,0.3,0 --no-armature --json"));
  EXPECT_NEAR(with["M"][1][1].get<double>() - without["M"][1][1].get<double>(), 107.815 * 107.815 * 200e-6, 1e-9);
  // --armature: none = --no-armature; reflected has the same diagonal as full but none of the
  // rotor couplings off the diagonal (spec/20 (3.131)).
  const nlohmann::json none = jsonOf(runTrajkit("inertia puma560 --q 0,-0.5,1,0,0.3,0 --armature none --json"));
  const nlohmann::json refl = jsonOf(runTrajkit("inertia puma560 --q 0,-0.5,1,0,0.3,0 --armature reflected --json"));
  double coupling = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(none["M"][i][j].get<double>(), without["M"][i][j].get<double>());
      if (i == j) {
        EXPECT_NEAR(refl["M"][i][i].get<double>(), with["M"][i][i].get<double>(), 1e-12);
      } else {
        EXPECT_NEAR(refl["M"][i][j].get<double>(), without["M"][i][j].get<double>(), 1e-12);
        coupling = std::max(coupling, std::abs(with["M"][i][j].get<double>() - refl["M"][i][j].get<double>()));
      }
    }
  EXPECT_GT(coupling, 1e-3);  // the full model's rotor couplings are there
  EXPECT_NE(runTrajkit("inertia puma560 --q 0,0,0,0,0,0 --armature half").exit_code, 0);
}

TEST(Cli, JointRatesReproduceTheJacobianRates) {
  // qd → [v; w] = J qd by `jacobian`, then `joint-rates` must give qd back (2.33); the qdd for a
  // commanded acceleration must satisfy [a; eps] = J qdd + Jdot qd exactly (its residual).
  const std::string q = "0.1,-0.5,0.4,0.3,0.6,-0.2";
  const nlohmann::json J = jsonOf(runTrajkit("jacobian puma560 --q " + q + " --json"))["J"];
  const double qd[6] = {0.3, -0.2, 0.5, 0.1, -0.4, 0.25};
  double y[6] = {0, 0, 0, 0, 0, 0};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) y[r] += J[r][c].get<double>() * qd[c];
  char args[512];
  std::snprintf(args, sizeof args, " --v %.17g,%.17g,%.17g --w %.17g,%.17g,%.17g", y[0], y[1], y[2], y[3], y[4], y[5]);
  const nlohmann::json j = jsonOf(runTrajkit("joint-rates puma560 --q " + q + args + " --a 0,0,0 --json"));
  EXPECT_EQ(j["method"], "inverse");
  EXPECT_EQ(j["status"], "ok");
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(j["qd"][i].get<double>(), qd[i], 1e-12) << i;
  EXPECT_LT(j["qdd_residual"].get<double>(), 1e-12);
  // At q = 0 the Puma's wrist is singular (θ5 = 0): rank 5, flagged, still finite.
  const nlohmann::json s = jsonOf(runTrajkit("joint-rates puma560 --q 0,0,0,0,0,0 --v 0.1,0,0 --w 0,0,0 --json"));
  EXPECT_EQ(s["status"], "singular");
  EXPECT_EQ(s["rank"], 5);
  const CommandResult bad = runTrajkit("joint-rates puma560 --q 0,0,0,0,0,0 --v 0.1,0,0 --w 0,0,0 --eps 0,0,1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "trajkit: error: --eps: needs --a as well (the linear acceleration)\n");
}

TEST(Cli, SingularInertiaIsANumericalFailure) {
  const CommandResult r = runTrajkit("forward-dynamics puma_book --q 0,0,0,0,0,0 --tau 0,0,0,0,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("trajkit: numerical failure: forward dynamics: the inertia matrix H(q) of robot 'puma_book' is not positive definite", 0), 0u) << r.err;
}

TEST(Cli, QuickCommandBadInputs) {
  CommandResult r = runTrajkit("fk puma560 --q 1,2,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "trajkit: error: --q: expected 6 comma-separated numbers, got 3\n");
  r = runTrajkit("fk puma560 --q 1,x,3,4,5,6");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "trajkit: error: --q: expected comma-separated finite numbers, got 'x' in '1,x,3,4,5,6'\n");
  r = runTrajkit("fk nosuchrobot --q 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("trajkit: error: unknown robot 'nosuchrobot'", 0), 0u) << r.err;
}

TEST(Cli, OptimizeKeepsStdoutAndCapturedStderrClean) {  // spec/70 T-I8: no Ipopt banner (sb yes, print_level 0)
  const std::string out = freshDirectory("optimize-clean");
  const CommandResult r = runTrajkit("solve problems/optimize/di_min_time.yaml --no-plots --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("Ipopt"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("ipopt iter"), std::string::npos) << r.err;  // progress only on a terminal
}

TEST(Cli, OptimizeIpoptLogGoesToTheOutputDirectoryOnly) {  // §O9.1 output.files: [ipopt_log]
  const std::string out = freshDirectory("optimize-ipopt-log");
  const std::string problem = out + "/di.yaml";
  {
    std::ifstream in(std::string(TRAJKIT_SOURCE_DIR) + "/problems/optimize/di_min_time.yaml");
    std::ostringstream text;
    text << in.rdbuf() << "output: {files: [ipopt_log]}\n";
    std::ofstream(problem) << text.str();
  }
  const CommandResult r = runTrajkit("solve '" + problem + "' --no-plots --out '" + out + "/result'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("Ipopt"), std::string::npos) << r.out;  // stdout stays clean
  std::ifstream log(out + "/result/ipopt.log");
  std::ostringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("This is Ipopt version 3.11.9"), std::string::npos);
  EXPECT_NE(text.str().find("EXIT: Optimal Solution Found."), std::string::npos);
  EXPECT_FALSE(std::ifstream(out + "/result/trajectory.csv").good());  // only the files asked for
}

}  // namespace
}  // namespace trajkit::test
