// Reliability of a solve as a user meets it: Ctrl-C / SIGTERM stop cleanly and leave no output
// directory; a long solve prints a progress line unless --quiet; the continuity warning of the
// main job; bounded and untrusted input (the files in tests/cli/bad/ cover the messages).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "run_command.hpp"

extern char** environ;

namespace trajkit::test {
namespace {

struct Interrupted {
  int exit_code = -1;
  std::string err;
};

/// Starts `trajkit solve FILE --out OUT [extra]`, sends `signal` after `seconds`, waits.
Interrupted solveAndSignal(const std::string& file, const std::string& out, int signal, double seconds,
                           const std::string& extra = "") {
  const std::string errFile = out + ".stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const std::string exe = TRAJKIT_EXE, path = std::string(TRAJKIT_SOURCE_DIR) + "/" + file;
  std::vector<std::string> args = {exe, "solve", path, "--out", out, "--no-plots"};
  if (!extra.empty()) args.push_back(extra);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  Interrupted r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(errFile);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

TEST(Reliability, CtrlCStopsWithoutOutputAndProgressIsShown) {
  const std::string out = freshDirectory("sigint") + "/result";
  // 3 s: past the first progress line at 2 s
  const Interrupted r = solveAndSignal("tests/cli/inputs/long_simulation.yaml", out, SIGINT, 3.0);
  EXPECT_EQ(r.exit_code, 128 + SIGINT) << r.err;
  EXPECT_NE(r.err.find("trajkit: interrupted, nothing written"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trajkit: solving long_simulation: 2."), std::string::npos) << r.err;  // 2.0 s, later when loaded
  EXPECT_NE(r.err.find(" s elapsed, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("% done, about "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Reliability, SigtermStopsWithoutOutputAndQuietHasNoProgress) {
  const std::string out = freshDirectory("sigterm") + "/result";
  const Interrupted r = solveAndSignal("tests/cli/inputs/long_simulation.yaml", out, SIGTERM, 2.5, "--quiet");
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.err;
  EXPECT_EQ(r.err.find("solving"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Reliability, MainJobReportsPaulsVelocityJump) {
  const std::string out = freshDirectory("paul") + "/result";
  const CommandResult r = runTrajkit("solve problems/planning/puma560_paul.yaml --no-plots --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the warning names the time, the joint, the cause and the remedy
  EXPECT_NE(r.err.find("trajkit: warning: joint 5 velocity jumps from 0.0714 to 0.339 between t = 0.74 s and 0.75 s"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Paul drive transform"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("orientation: rotvec_quartic"), std::string::npos) << r.err;
  std::ifstream in(out + "/result.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& v = j["continuity"]["velocity"];
  EXPECT_EQ(v["joint"], 5);
  EXPECT_NEAR(v["t"].get<double>(), 0.74, 1e-9);
  EXPECT_FALSE(v["guaranteed"].get<bool>());
  EXPECT_GT(v["max_jump"].get<double>(), 0.25);
  // the pose stays continuous: only the part of Δq that the step of q̇ inside the interval
  // leaves unexplained (6.2e-5 rad, against Δt·Δq̇ = 2.7e-3)
  EXPECT_LT(j["continuity"]["position"]["max_jump"].get<double>(), 1e-4);
  EXPECT_TRUE(j["continuity"]["position"]["guaranteed"].get<bool>());
  EXPECT_EQ(j["continuity"]["velocity_jump_count"], 4);  // t = 0.74, 1.49, 1.68, 2.43 s
  // --quiet: the same report, no warning on the terminal
  const CommandResult q = runTrajkit("solve problems/planning/puma560_paul.yaml --no-plots --quiet --out '" + out + "'");
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.err.find("warning"), std::string::npos) << q.err;
}

TEST(Reliability, SmoothPlanHasNoWarning) {
  const std::string out = freshDirectory("rotvec") + "/result";
  const CommandResult r = runTrajkit("solve problems/planning/puma560_rotvec.yaml --no-plots --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  std::ifstream in(out + "/result.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["continuity"]["velocity"]["guaranteed"].get<bool>());
  EXPECT_TRUE(j["continuity"]["warning"].is_null());
}

TEST(Reliability, HugeOrDeviceInputFilesAreRefusedUnread) {
  // /dev/zero has no size: the bounded read stops after the limit instead of filling memory
  const CommandResult z = runTrajkit("check /dev/zero");
  EXPECT_EQ(z.exit_code, 2);
  EXPECT_EQ(z.err, "trajkit: error: /dev/zero: file larger than 32 MiB: not a problem or robot file\n");
  const CommandResult d = runTrajkit("check tests/cli");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_EQ(d.err, "trajkit: error: tests/cli: is a directory, not a file\n");
}

}  // namespace
}  // namespace trajkit::test
