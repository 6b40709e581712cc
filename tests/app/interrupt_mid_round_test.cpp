// An interrupt ends a command promptly even in the middle of one long allocation round, not
// only between events. data/large_team_1024.yaml's first round (50 agents pricing 1500 tasks
// at D_T = 9 on the 1024 x 1024 forest) is most of the time a one-round run takes; the signal
// arrives half-way through that time, and the command must be gone within a quarter of it (a
// binary that polls only between events waits for the rest of the round, about half), with
// exit status 128 + signal, an empty but complete runs.csv and no temporary file left.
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
  auto spawn = [&](std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    return pid;
  };
  // How long the set-up and the first round take on this machine: a run that stops after it.
  const auto calibrating = std::chrono::steady_clock::now();
  int calibrated = 0;
  const pid_t first = spawn({exe, "run", scenario, "--jobs", "1", "--quiet", "--no-render", "--set",
                             "mission.max_steps=1", "--out", dir + "-first"});
  ASSERT_EQ(waitpid(first, &calibrated, 0), first);
  ASSERT_TRUE(WIFEXITED(calibrated) && WEXITSTATUS(calibrated) == 0);
  const auto one_round = std::chrono::steady_clock::now() - calibrating;
  fs::remove_all(dir + "-first");
  // The whole mission, signalled half-way through that time: the set-up is a small part of it
  // (about 0.6 s of 4.6 s on an idle 2-core machine), so the signal arrives inside the round.
  const pid_t pid = spawn({exe, "run", scenario, "--jobs", "1", "--quiet", "--out", dir});
  std::this_thread::sleep_for(one_round / 2);
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  // Between-events polling alone would wait for the rest of the first round.
  const double round_s = std::chrono::duration<double>(one_round).count();
  EXPECT_LT(seconds, round_s / 4) << "the interrupt was not seen inside the round (a one-round run: " << round_s
                                  << " s)";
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
