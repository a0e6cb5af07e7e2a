// monte_carlo as a real child process: killed by SIGKILL mid-way
// through a campaign, `--resume` finishes it with files byte-identical to an
// uninterrupted run; the progress bar on a pseudo-terminal (runs done/total,
// rate, time left, carriage-return redraws that fit the terminal, a complete
// final state) and the progress lines on a pipe.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Runs of one SDDRE controller, 2 s each at 1 kHz: about 25 ms of work a run
/// in release (10x that under ASan), so the first runs finish within a
/// fraction of a second and the campaign takes many times longer than the
/// 2 ms poll that catches them.
std::vector<std::string> campaign_arguments(long runs) {
  return {"--runs",       std::to_string(runs),     "--tf", "2", "--no-plots", "--threads", "2",
          "--controller", "sddre/lyapunov-negative"};
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

long complete_lines(const std::string& text) {
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

/// Starts monte_carlo with `arguments`; stdout to stdout_file; stderr to the
/// descriptor stderr_fd (closed in the parent by the caller) or, when it is
/// -1, to stderr_file.
pid_t spawn(const std::vector<std::string>& arguments, const fs::path& stdout_file, int stderr_fd = -1,
            const fs::path& stderr_file = "/dev/null") {
  std::vector<std::string> argv_text{QSDDRE_MONTE_CARLO};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (stderr_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stderr_fd, 2);
    posix_spawn_file_actions_addclose(&actions, stderr_fd);
  } else {
    posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

int wait_status(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

int run_to_end(const std::vector<std::string>& arguments, const fs::path& dir) {
  const int status = wait_status(spawn(arguments, dir / "stdout", -1, dir / "stderr"));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Every file below dir, by relative path.
std::map<std::string, std::string> files_below(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) out[fs::relative(entry.path(), dir).string()] = read(entry.path());
  return out;
}

class MonteCarloProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("qsddre_monte_carlo_process_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MonteCarloProcess, SigkillMidCampaignThenResumeEqualsTheUninterruptedRun) {
  constexpr long kRunsBeforeKill = 3;
  long runs = 40;
  bool killed = false;
  const fs::path out = dir_ / "killed";
  // If the child ever finished before the poll caught it (it cannot at 40 runs
  // unless the machine is 10x faster than this one), retry with a bigger one.
  for (int attempt = 0; attempt < 4 && !killed; ++attempt, runs *= 4) {
    fs::remove_all(out);
    std::vector<std::string> arguments = campaign_arguments(runs);
    arguments.insert(arguments.end(), {"--out", out.string()});
    const pid_t pid = spawn(arguments, dir_ / "killed_stdout", -1, dir_ / "killed_stderr");
    ASSERT_GT(pid, 0);
    bool exited = false;
    int status = 0;
    while (!exited && complete_lines(read(out / "runs.csv")) < 1 + kRunsBeforeKill) {
      exited = waitpid(pid, &status, WNOHANG) == pid;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (exited) continue;  // finished (or failed) before the kill: examined below if it keeps happening
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    status = wait_status(pid);
    killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }
  ASSERT_TRUE(killed) << "the child finished before the kill in every attempt; last stderr:\n"
                      << read(dir_ / "killed_stderr");
  runs /= 4;  // the attempt that was killed

  // What the kill left: the journal's complete lines, nothing of the final output.
  const std::string journal = read(out / "runs.csv");
  const long finished = complete_lines(journal) - 1;  // minus the header
  EXPECT_GE(finished, kRunsBeforeKill);
  EXPECT_LT(finished, runs) << "the kill came after the last run";
  for (const char* final_file : {"table.csv", "table.md", "provenance.json", "histogram_final_error.csv"})
    EXPECT_FALSE(fs::exists(out / final_file)) << final_file << " exists after a kill before the campaign ended";

  std::vector<std::string> resume = campaign_arguments(runs);
  resume.insert(resume.end(), {"--out", out.string(), "--resume"});
  ASSERT_EQ(run_to_end(resume, dir_), 0) << read(dir_ / "stderr");
  EXPECT_NE(read(dir_ / "stderr").find(" (" + std::to_string(finished) + " resumed)"), std::string::npos)
      << read(dir_ / "stderr");
  const std::string resumed_stdout = read(dir_ / "stdout");

  std::vector<std::string> uninterrupted = campaign_arguments(runs);
  uninterrupted.insert(uninterrupted.end(), {"--out", (dir_ / "uninterrupted").string()});
  ASSERT_EQ(run_to_end(uninterrupted, dir_), 0) << read(dir_ / "stderr");
  EXPECT_EQ(resumed_stdout, read(dir_ / "stdout"));  // the table

  std::map<std::string, std::string> want = files_below(dir_ / "uninterrupted");
  std::map<std::string, std::string> got = files_below(out);
  ASSERT_TRUE(want.count("provenance.json") && got.count("provenance.json"));
  want.erase("provenance.json");  // the command line and the date differ
  got.erase("provenance.json");
  ASSERT_TRUE(want.count("runs.csv") && want.count("table.csv") && want.count("campaign.json"));
  EXPECT_EQ(complete_lines(want["runs.csv"]), 1 + runs);
  for (const auto& [name, text] : want) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(got.count(name));
    EXPECT_EQ(got[name], text);
  }
  EXPECT_EQ(got.size(), want.size());  // no stray file (a temporary of an interrupted write, say)
}

/// One progress report: "D/T runs  R runs/s  elapsed E  left L".
struct Report {
  long done = 0, total = 0;
  double rate = 0.0;
  long elapsed_s = 0;
  long left_s = -1;  ///< -1: "--" (no rate yet)
};

std::string minutes_seconds(long s) {
  return std::to_string(s / 60) + "m" + (s % 60 < 10 ? "0" : "") + std::to_string(s % 60) + "s";
}

/// Parses a report; false if `text` is not exactly one (the numbers read
/// back are formatted again and must give the same text). No std::regex:
/// GCC 12 warns inside it under the sanitizers, and CI builds with -Werror.
bool parse_report(const std::string& text, Report& r) {
  long elapsed_m = 0, elapsed_s = 0, left_m = 0, left_s = 0;
  const int read = std::sscanf(text.c_str(), "%ld/%ld runs  %lf runs/s  elapsed %ldm%lds  left %ldm%lds", &r.done,
                               &r.total, &r.rate, &elapsed_m, &elapsed_s, &left_m, &left_s);
  if (read < 5) return false;
  r.elapsed_s = elapsed_m * 60 + elapsed_s;
  r.left_s = read == 7 ? left_m * 60 + left_s : -1;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.2f", r.rate);
  return text == std::to_string(r.done) + "/" + std::to_string(r.total) + " runs  " + rate + " runs/s  elapsed " +
                     minutes_seconds(r.elapsed_s) + "  left " + (r.left_s < 0 ? "--" : minutes_seconds(r.left_s));
}

/// A bar draw: "[" filled '#', empty '.', "] " stats, spaces.
struct Bar {
  std::size_t filled = 0, empty = 0;
  std::string stats;        ///< without the trailing spaces
  std::size_t visible = 0;  ///< length without the trailing spaces
};

bool parse_bar(const std::string& draw, Bar& b) {
  if (draw.empty() || draw[0] != '[') return false;
  b.filled = draw.find_first_not_of('#', 1) - 1;
  b.empty = draw.find_first_not_of('.', 1 + b.filled) - 1 - b.filled;
  const std::size_t stats = 1 + b.filled + b.empty;
  if (stats + 2 > draw.size() || draw.compare(stats, 2, "] ") != 0) return false;
  b.visible = draw.find_last_not_of(' ') + 1;
  b.stats = draw.substr(stats + 2, b.visible - stats - 2);
  return true;
}

/// Time left must be what is left at the rate shown.
void expect_consistent(const Report& r) {
  EXPECT_LE(r.done, r.total);
  if (r.done == 0) return;
  EXPECT_GT(r.rate, 0.0);
  ASSERT_GE(r.left_s, 0);
  // Left is rounded to whole seconds (up to 0.5 s off; 1 s allowed), and the
  // rate shown to 2 decimals (+-0.005, so left recomputed from it is off by up
  // to left * 0.005 / rate).
  const double left_s = static_cast<double>(r.total - r.done) / r.rate;
  EXPECT_NEAR(static_cast<double>(r.left_s), left_s, 1.0 + left_s * 0.005 / r.rate);
}

/// What monte_carlo wrote to stderr when it was a pseudo-terminal (72
/// columns, raw: no "\n" -> "\r\n", so the bytes read are the bytes
/// written) or a pipe.
struct Captured {
  std::string stderr_text;
  int status = 0;
  double wall_s = 0.0;
  long runs = 0;
};
constexpr unsigned short kColumns = 72;
constexpr double kIntervalS = 0.1;  // --progress-interval on the pipe

Captured capture_stderr(bool terminal, long runs, const fs::path& dir) {
  int reader = -1, writer = -1;
  if (terminal) {
    winsize size{};
    size.ws_col = kColumns;
    size.ws_row = 24;
    termios raw{};
    cfmakeraw(&raw);
    if (openpty(&reader, &writer, nullptr, &raw, &size) != 0) return {};
  } else {
    int fds[2];
    if (pipe(fds) != 0) return {};
    reader = fds[0];
    writer = fds[1];
  }
  std::vector<std::string> arguments = campaign_arguments(runs);
  arguments.insert(arguments.end(), {"--progress-interval", "0.1", "--out", (dir / "progress").string()});
  fs::remove_all(dir / "progress");
  const auto start = Clock::now();
  const pid_t pid = spawn(arguments, dir / "stdout", writer);
  close(writer);
  Captured out;
  out.runs = runs;
  char buffer[4096];
  // Until EOF (pipe) or EIO (pty) once the child has closed its end.
  for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR);)
    if (n > 0) out.stderr_text.append(buffer, static_cast<std::size_t>(n));
  close(reader);
  out.status = pid > 0 ? wait_status(pid) : -1;
  out.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

/// A campaign that lasts at least 1 s, so the reporter (which wakes every
/// 0.25 s) reports on the way: 30 runs take about 0.4 s on an idle machine
/// here (4 s under ASan); a faster machine gets 4x or 16x that.
Captured capture_a_second_of_progress(bool terminal, const fs::path& dir) {
  Captured c;
  for (long runs = 30; runs <= 30 * 16 && c.wall_s < 1.0; runs *= 4) c = capture_stderr(terminal, runs, dir);
  return c;
}

TEST_F(MonteCarloProcess, ProgressBarOnATerminalRedrawsInPlaceAndEndsComplete) {
  const Captured c = capture_a_second_of_progress(true, dir_);
  const std::string& terminal = c.stderr_text;
  ASSERT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0) << terminal;
  const long runs = c.runs;

  // The bar: from the first carriage return to the newline after the last one.
  const std::size_t first = terminal.find('\r');
  ASSERT_NE(first, std::string::npos) << terminal;
  const std::size_t end = terminal.find('\n', terminal.rfind('\r'));
  ASSERT_NE(end, std::string::npos) << "the bar's final state does not end its line";
  std::vector<std::string> draws;
  std::istringstream bar(terminal.substr(first + 1, end - first - 1));
  for (std::string draw; std::getline(bar, draw, '\r');) draws.push_back(draw);
  ASSERT_GE(draws.size(), 2u) << terminal;  // redrawn every 0.25 s; the final draw
  std::size_t previous_length = 0, bar_width = 0;
  long previous_done = 0;
  bool midway = false;
  for (const auto& draw : draws) {
    SCOPED_TRACE(draw);
    EXPECT_LT(draw.size(), kColumns);  // one terminal line, so "\r" redraws all of it
    EXPECT_GE(draw.size(), previous_length) << "leaves the end of the previous draw on screen";
    Bar bar_draw;
    ASSERT_TRUE(parse_bar(draw, bar_draw));
    Report r;
    ASSERT_TRUE(parse_report(bar_draw.stats, r));
    EXPECT_EQ(r.total, runs);
    EXPECT_GE(r.done, previous_done);
    expect_consistent(r);
    const std::size_t width = bar_draw.filled + bar_draw.empty;
    if (bar_width == 0) bar_width = width;
    EXPECT_EQ(width, bar_width) << "the bar changes its width";
    EXPECT_EQ(static_cast<long>(bar_draw.filled), static_cast<long>(width) * r.done / r.total);
    midway = midway || (r.done > 0 && r.done < r.total);
    previous_length = bar_draw.visible;
    previous_done = r.done;
  }
  EXPECT_TRUE(midway) << "no draw between the start and the end";
  Report final_state;
  Bar final_bar;
  ASSERT_TRUE(parse_bar(draws.back(), final_bar));
  ASSERT_TRUE(parse_report(final_bar.stats, final_state));
  EXPECT_EQ(final_state.done, runs);
  EXPECT_EQ(final_bar.empty, 0u) << "the final bar is not full";
  EXPECT_EQ(final_state.left_s, 0);
}

TEST_F(MonteCarloProcess, ProgressOnAPipeIsALineEveryIntervalAndAFinalOne) {
  const Captured c = capture_a_second_of_progress(false, dir_);
  const std::string& text = c.stderr_text;
  const double wall_s = c.wall_s;
  ASSERT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0) << text;
  const long runs = c.runs;
  EXPECT_EQ(text.find('\r'), std::string::npos) << "a bar on a pipe";

  std::vector<Report> reports;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    Report r;
    if (line.rfind("monte_carlo: ", 0) == 0 && parse_report(line.substr(13), r))
      reports.push_back(r);
    else
      EXPECT_EQ(line.find(" runs/s"), std::string::npos) << "a malformed progress line: " << line;
  }
  ASSERT_GE(reports.size(), 2u) << text;  // at least one line on the way and the final one
  // Lines come at most once per interval (the reporter checks every 0.25 s).
  EXPECT_LE(static_cast<double>(reports.size() - 1), wall_s / std::max(kIntervalS, 0.25) + 1.0) << text;
  long previous_done = 0;
  for (const auto& r : reports) {
    EXPECT_EQ(r.total, runs);
    EXPECT_GE(r.done, previous_done);
    expect_consistent(r);
    previous_done = r.done;
  }
  EXPECT_EQ(reports.back().done, runs);
  EXPECT_EQ(reports.back().left_s, 0);
}

}  // namespace
