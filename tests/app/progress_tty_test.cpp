// Progress of a long single run through the real binary: a redrawn line when stderr is a
// terminal (a pseudo-terminal here), plain lines when it is not.
#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// 50 agents bidding on 200 tasks at D_T = 6 for 40 steps (8 rounds): about 3.7 s on an idle
// 2-core machine, most of it bundle pricing, past the 2 s after which progress shows.
std::vector<std::string> long_run_args(const fs::path& out) {
  return {MRTASIM_EXE,
          "run",
          mrta::testing::data("large_team.yaml"),
          "--set",
          "mission.max_steps=40",
          "--set",
          "tasks.initial=200",
          "--no-render",
          "--jobs",
          "1",
          "--out",
          out.string()};
}

// Runs the command with stdin, stdout and stderr on a pseudo-terminal; returns what it wrote.
std::string run_on_pty(const std::vector<std::string>& args, int& status) {
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::string text;
  if (pid < 0) return text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(master, buf, sizeof buf);
    if (n > 0) {
      text.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO once the child has closed its side
    }
  }
  close(master);
  waitpid(pid, &status, 0);
  return text;
}

TEST(ProgressTty, RedrawnLineOnATerminal) {
  const fs::path out = mrta::testing::scratch("mrtasim-tty-", "pty");
  int status = -1;
  const std::string text = run_on_pty(long_run_args(out), status);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << text;
  // Redrawn in place: a carriage return before the text, erase to the end of the line after.
  const std::size_t at = text.find("\rrun 0: step ");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find("/40, tasks ", at), std::string::npos) << text;
  EXPECT_NE(text.find("/200, ", at), std::string::npos) << text;
  EXPECT_NE(text.find("ETA ", at), std::string::npos) << text;
  EXPECT_NE(text.find("\033[K", at), std::string::npos) << text;
  // The line is ended before the summary starts.
  const std::size_t summary = text.find("summary of large-team");
  ASSERT_NE(summary, std::string::npos) << text;
  EXPECT_GT(summary, at);
  EXPECT_EQ(text[summary - 1], '\n');
  fs::remove_all(out);
}

TEST(ProgressTty, PlainLinesOtherwise) {
  const fs::path out = mrta::testing::scratch("mrtasim-tty-", "pipe");
  std::string args;
  for (const std::string& a : long_run_args(out)) args += (args.empty() ? "" : " ") + a;
  const mrta::testing::Output o = mrta::testing::run(args.substr(args.find(' ') + 1));
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_EQ(o.text.find('\r'), std::string::npos) << o.text;
  EXPECT_EQ(o.text.find('\033'), std::string::npos) << o.text;
  const std::size_t at = o.text.find("run 0: step ");
  ASSERT_NE(at, std::string::npos) << o.text;
  EXPECT_TRUE(at == 0 || o.text[at - 1] == '\n') << o.text;
  EXPECT_NE(o.text.find("ETA ", at), std::string::npos) << o.text;
  EXPECT_NE(o.text.find('\n', at), std::string::npos) << o.text;
  // --quiet: nothing at all.
  const mrta::testing::Output quiet = mrta::testing::run(args.substr(args.find(' ') + 1) + " --force --quiet");
  ASSERT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.text, "");
  fs::remove_all(out);
}

}  // namespace
