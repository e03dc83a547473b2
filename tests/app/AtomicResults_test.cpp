// A run's files are written completely or not at all (output/ResultFolder.h, docs/reliability.md):
// a failing, an interrupted (SIGINT, SIGTERM) and a killed (SIGKILL) run leave the previous
// run's files intact as a set; no temporary is left behind (after a SIGKILL: once the next run
// has started). And a scenario's name never leads a default output folder outside out/.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "support/TempFiles.h"

extern char** environ;

namespace railcar::test {
namespace {

namespace fs = std::filesystem;

/// name -> contents of every file under `dir`, recursively.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = readText(e.path().string());
  return files;
}

/// Entries of `dir` whose name starts with '.' (the temporaries).
std::vector<std::string> hiddenEntries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') names.push_back(e.path().string());
  }
  return names;
}

std::string bounceWithName(const TempDir& dir, const std::string& name) {
  const std::string text = readText(RAILCAR_SOURCE_DIR "/models/scenarios/bounce.yaml");
  const std::string path = dir.file("scenario.yaml");
  writeText(path, replaced(text, "name: bounce", "name: \"" + name + "\""));
  return path;
}

/// Starts `railcar run ... --out OUT`, waits until its temporary folder exists, sends `sig`.
int interruptedRun(const TempDir& dir, const std::string& out, int sig) {
  std::vector<std::string> args = {RAILCAR_BINARY, "run", "--quiet", "--scenario", "rocking", "--duration-s", "30",
                                   "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, RAILCAR_BINARY, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  const std::string prefix = ".out.tmp-" + std::to_string(pid);
  bool started = false;
  for (int i = 0; i < 600 && !started; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (e.path().filename().string().rfind(prefix, 0) == 0) started = true;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));   // inside the run
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

class AtomicResults : public ::testing::Test {
 protected:
  void SetUp() override {
    out = dir.file("out");
    const CommandResult first = runRailcar("run --quiet --scenario bounce --duration-s 0.2 --out " + out);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    previous = snapshot(out);
    ASSERT_EQ(previous.size(), 2u);
  }
  void expectPreviousSetAndNoTemporaries() {
    EXPECT_EQ(snapshot(out), previous);
    EXPECT_EQ(hiddenEntries(dir.path()), std::vector<std::string>{});
  }
  TempDir dir;
  std::string out;
  std::map<std::string, std::string> previous;
};

TEST_F(AtomicResults, AFailingRunLeavesThePreviousSet) {
  // a 0xFF byte in the name makes the JSON serializer throw after the time series is written
  const std::string scenario = bounceWithName(dir, "bad\xff");
  const CommandResult r = runRailcar("run --quiet --duration-s 0.2 --scenario " + scenario + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("railcar: error: ", 0), 0u) << r.err;
  expectPreviousSetAndNoTemporaries();
}

TEST_F(AtomicResults, AnInterruptedRunLeavesThePreviousSet) {
  for (int sig : {SIGINT, SIGTERM}) {
    const int status = interruptedRun(dir, out, sig);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    expectPreviousSetAndNoTemporaries();
  }
}

TEST_F(AtomicResults, AKilledRunLeavesThePreviousSetAndTheNextRunRemovesItsTemporary) {
  const int status = interruptedRun(dir, out, SIGKILL);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  EXPECT_EQ(snapshot(out), previous);
  EXPECT_EQ(hiddenEntries(dir.path()).size(), 1u);   // SIGKILL cannot be caught
  const CommandResult next = runRailcar("run --quiet --scenario bounce --duration-s 0.3 --out " + out);
  ASSERT_EQ(next.exit_code, 0) << next.err;
  EXPECT_NE(snapshot(out), previous);
  EXPECT_EQ(snapshot(out).size(), 2u);
  EXPECT_EQ(hiddenEntries(dir.path()), std::vector<std::string>{});
}

TEST_F(AtomicResults, AFolderWithOtherFilesIsRefusedBeforeTheRun) {
  writeText(out + "/notes.txt", "mine");
  const CommandResult r = runRailcar("run --quiet --scenario bounce --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "railcar: error: --out: '" + out +
                       "' holds 'notes.txt', which this command does not write; a result replaces the whole "
                       "folder, so name a new folder or a previous result's\n");
  EXPECT_EQ(readText(out + "/notes.txt"), "mine");
}

TEST(OutputFolder, AScenarioNameNeverLeavesOut) {
  TempDir dir;
  const std::string scenario = bounceWithName(dir, "../../etc/x");
  const CommandResult r =
      runRailcar("--version >/dev/null && cd " + dir.path() + " && " + RAILCAR_BINARY +
                 " run --quiet --duration-s 0.1 --scenario " + scenario);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir.file("out/_._.._etc_x/summary.json")));
  std::vector<std::string> top;
  for (const auto& e : fs::directory_iterator(dir.path())) top.push_back(e.path().filename().string());
  std::sort(top.begin(), top.end());
  EXPECT_EQ(top, (std::vector<std::string>{"out", "scenario.yaml"}));
}

}  // namespace
}  // namespace railcar::test
