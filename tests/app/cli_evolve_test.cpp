// stylevo-cli evolve end to end with the paper's operators, n = 2 (10 offspring a generation, ~10 s of CPU each):
// a run killed with SIGKILL in the middle of a generation and resumed writes exactly the files of an uninterrupted
// run (the kill comes 1.5 s into generation 2); bad arguments exit 2. Cost: ~3 runs of 2 generations, ~1 min of CPU.
#include "support/cli_run.h"
#include "support/meshes.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using stylevo::test::CliRun;
using stylevo::test::runCli;

std::string freshDir(const std::string& name) {
  const std::string dir = stylevo::test::outputPath(name);
  fs::remove_all(dir);
  return dir;
}

std::map<std::string, std::string> generationFiles(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.rfind("gen-", 0) != 0 && rel.rfind("exemplars", 0) != 0) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out[rel] = s.str();
  }
  return out;
}

const std::string kRun = "--population 2 --generations 2 --seed 3";

TEST(CliEvolve, UnknownFlagsAndChangesOnResumeExitTwo) {
  EXPECT_EQ(runCli("evolve --populaton 4").exitCode, 2);
  EXPECT_EQ(runCli("evolve --scheme best").exitCode, 2);
  EXPECT_EQ(runCli("evolve --resume /nonexistent --seed 4").exitCode, 2);
  const CliRun r = runCli("evolve --resume /nonexistent/session");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.out.find("/nonexistent/session/session.json"), std::string::npos) << r.out;
}

TEST(CliEvolve, AKilledRunResumesToTheFilesOfAnUninterruptedOne) {
  const std::string whole = freshDir("cli_evolve_whole");
  const CliRun a = runCli("evolve --session \"" + whole + "\" " + kRun + " --threads 1");
  ASSERT_EQ(a.exitCode, 0) << a.out;
  EXPECT_NE(a.out.find("generation 2: best F "), std::string::npos) << a.out;

  // The same run on 2 threads, killed once generation 1 is whole and generation 2 is under way.
  const std::string killed = freshDir("cli_evolve_killed");
  const std::vector<std::string> argv = {STYLEVO_CLI_PATH, "evolve", "--session", killed, "--population", "2",
                                         "--generations",  "2",      "--seed",    "3",    "--threads",    "2"};
  std::vector<char*> cargv;
  for (const std::string& s : argv) cargv.push_back(const_cast<char*>(s.c_str()));
  cargv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  ASSERT_EQ(posix_spawn(&pid, STYLEVO_CLI_PATH, &actions, nullptr, cargv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  const fs::path first = fs::path(killed) / "gen-0001" / "generation.json";
  for (int i = 0; i < 6000 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(first));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // into generation 2
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  EXPECT_FALSE(fs::exists(fs::path(killed) / "gen-0002" / "generation.json"));

  const CliRun r = runCli("evolve --resume \"" + killed + "\" --generations 2 --threads 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("resuming"), std::string::npos) << r.out;
  const auto x = generationFiles(whole), y = generationFiles(killed);
  EXPECT_EQ(x.size(), y.size());
  for (const auto& [name, text] : x) {
    ASSERT_TRUE(y.count(name)) << name;
    EXPECT_TRUE(y.at(name) == text) << name << " differs";
  }
}

} // namespace
