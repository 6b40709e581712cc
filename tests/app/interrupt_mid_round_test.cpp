// An interrupt ends a command promptly even in the middle of one long allocation round, not
// only between events. data/large_team_1024.yaml's first round (50 agents pricing 500 tasks at
// D_T = 9 on the 1024 x 1024 forest, 500 distance fields of a million cells) starts about 0.6 s
// in and takes about 6 s on an idle 2-core machine (several times that on a slower or loaded
// one; a binary that polls only between events waits for all of it); the signal arrives 4 s
// in, and the command must be gone within 10 s, with exit status 128 + signal, an empty but
// complete runs.csv and no temporary file left.
#include "cli_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace mrta {
namespace {

namespace fs = std::filesystem;
using testing::data;
using testing::slurp;

TEST(InterruptMidRound, EndsInsideTheFirstRound) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sanitizers slow the set-up past the moment of the signal; the Release run checks this";
#endif
  const fs::path out = fs::temp_directory_path() / ("mrta-midround-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string exe = MRTASIM_EXE, scenario = data("large_team_1024.yaml"), dir = out.string();
  std::vector<std::string> args = {exe, "run", scenario, "--jobs", "1", "--quiet", "--out", dir};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  // Between-events polling alone would wait for the whole first round.
  EXPECT_LT(seconds, 10.0) << "the interrupt was not seen inside the round";
  std::istringstream runs(slurp(out / "runs.csv"));
  std::string header, row;
  std::getline(runs, header);
  EXPECT_EQ(header.rfind("scenario,map,", 0), 0u);
  EXPECT_FALSE(std::getline(runs, row)) << "an unfinished run was written: " << row;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  fs::remove_all(out);
}

}  // namespace
}  // namespace mrta
