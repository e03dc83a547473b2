#include "app/Plotting.h"
#include "core/DataDirectory.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

extern char** environ;

namespace railcar::app {

namespace {

constexpr const char* kInstallHint = "apt-get install python3-matplotlib python3-numpy";

struct SpawnResult {
  bool started = false;
  int error = 0;          // errno of a failed start
  int exit_code = -1;     // the child's exit status, if it exited
  int signal = 0;         // the signal that ended it, if any
};

/// Runs argv[0] (an absolute path) with argv, waits for it. quiet: stdout and stderr to /dev/null.
SpawnResult spawnAndWait(const std::vector<std::string>& args, bool quiet) {
  SpawnResult r;
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.error = rc;
    return r;
  }
  r.started = true;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      r.error = errno;
      return r;
    }
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace

std::string plotInterpreter() {
  const char* env = std::getenv("RAILCAR_PLOT_PYTHON");
  if (env != nullptr && *env != '\0') return env;
  return "/usr/bin/python3";
}

std::string plotScript() { return dataDirectory() + "/tools/plot.py"; }

PlotStatus plotDirectory(const std::string& kind, const std::string& dir, std::ostream& diagnostics, bool quiet) {
  // the run's own output comes first
  std::cout.flush();
  std::fflush(stdout);
  const std::string python = plotInterpreter();
  if (::access(python.c_str(), X_OK) != 0) {
    diagnostics << "railcar: note: --plot skipped: " << python << " not found; install it with `apt-get install python3 "
                << "python3-matplotlib python3-numpy`\n";
    return PlotStatus::Unavailable;
  }
  const SpawnResult probe = spawnAndWait({python, "-c", "import matplotlib, numpy"}, true);
  if (!probe.started || probe.exit_code != 0) {
    diagnostics << "railcar: note: --plot skipped: " << python << " cannot import matplotlib; install it with `"
                << kInstallHint << "`\n";
    return PlotStatus::Unavailable;
  }
  const std::string script = plotScript();
  if (::access(script.c_str(), R_OK) != 0) {
    diagnostics << "railcar: plot failed: the plotting tool " << script << " is missing; the run's files are written\n";
    return PlotStatus::Failed;
  }
  const SpawnResult r = spawnAndWait({python, script, kind, dir}, quiet);
  if (!r.started) {
    diagnostics << "railcar: plot failed: cannot start " << python << ": " << std::strerror(r.error)
                << "; the run's files are written\n";
    return PlotStatus::Failed;
  }
  if (r.signal != 0) {
    diagnostics << "railcar: plot failed: " << script << " was killed by signal " << r.signal
                << "; the run's files are written\n";
    return PlotStatus::Failed;
  }
  if (r.exit_code != 0) {
    diagnostics << "railcar: plot failed: " << script << " " << kind << " " << dir << " exited with status " << r.exit_code
                << "; the run's files are written\n";
    return PlotStatus::Failed;
  }
  return PlotStatus::Plotted;
}

PlotStatus plotRunDirectory(const std::string& dir, std::ostream& diagnostics) {
  return plotDirectory("run", dir, diagnostics);
}

}  // namespace railcar::app
