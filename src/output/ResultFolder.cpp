#include "output/ResultFolder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "core/Error.h"
#include "core/InputSpelling.h"

namespace railcar {

namespace fs = std::filesystem;

std::string defaultOutputFolder(const std::string& prefix, const std::string& scenario_name) {
  std::string name;
  for (char c : scenario_name) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                       c == '_' || c == '-';
    name += plain ? c : '_';
    if (name.size() >= 100) break;
  }
  while (!name.empty() && name.front() == '.') name.front() = '_';   // no "..", no hidden folder
  if (name.empty()) name = "unnamed";
  return "out/" + prefix + name;
}

namespace {

// ---- the temporary folders to remove on SIGINT / SIGTERM (async-signal-safe: fixed storage)
constexpr std::size_t kSlots = 16;
constexpr std::size_t kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> g_paths{};
std::array<std::atomic<bool>, kSlots> g_used{};
std::once_flag g_handlers_installed;

void removeTreeFromHandler(const char* path) {
  // fork + execve + waitpid are async-signal-safe; std::filesystem is not
  const pid_t pid = fork();
  if (pid == 0) {
    char rm[] = "/bin/rm", rf[] = "-rf", dd[] = "--";
    char* argv[] = {rm, rf, dd, const_cast<char*>(path), nullptr};
    char* envp[] = {nullptr};
    execve(rm, argv, envp);
    _exit(127);
  }
  if (pid > 0) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

extern "C" void removeTemporariesAndDie(int sig) {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (g_used[i].load()) removeTreeFromHandler(g_paths[i].data());
  signal(sig, SIG_DFL);
  raise(sig);
}

void installHandlers() {
  struct sigaction sa {};
  sa.sa_handler = removeTemporariesAndDie;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

}  // namespace

void removeResultTemporariesOnSignals() { std::call_once(g_handlers_installed, installHandlers); }

namespace {

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (g_used[i].load()) continue;
    std::memcpy(g_paths[i].data(), path.c_str(), path.size() + 1);
    g_used[i].store(true);
    return static_cast<int>(i);
  }
  return -1;
}

void unregisterTemporary(const std::string& path) {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (g_used[i].load() && path == g_paths[i].data()) g_used[i].store(false);
}

/// True if process `pid` is gone (or a zombie: killed, not yet reaped).
bool processGone(long pid) {
  if (pid <= 0) return true;
  if (kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (f == nullptr) return false;
  char state = '?';
  const int read = std::fscanf(f, "%*d (%*[^)]) %c", &state);
  std::fclose(f);
  return read == 1 && (state == 'Z' || state == 'X');
}

/// Removes `.NAME.tmp-PID-*` folders next to `destination` whose process is gone (a SIGKILL).
void removeStaleTemporaries(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (processGone(pid)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

}  // namespace

ResultFolder::ResultFolder(std::string destination, std::vector<std::string> entries, std::string option)
    : destination_(std::move(destination)), option_(option.empty() ? spellInput("out") : std::move(option)) {
  fs::path dest = fs::path(destination_).lexically_normal();
  if (dest.filename().empty()) dest = dest.parent_path();   // "dir/"
  const std::string leaf = dest.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..")
    throw Error(option_ + ": '" + destination_ + "' is not a folder railcar can replace; name a new or result folder");
  std::error_code ec;
  if (fs::exists(dest, ec)) {
    if (!fs::is_directory(dest, ec)) throw Error(option_ + ": '" + destination_ + "' exists and is not a folder");
    for (fs::directory_iterator it(dest, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const bool own = std::find(entries.begin(), entries.end(), name) != entries.end() ||
                       name.rfind(".", 0) == 0;   // our own hidden temporaries of single files
      if (!own)
        throw Error(option_ + ": '" + destination_ + "' holds '" + name +
                    "', which this command does not write; a result replaces the whole folder, so name a new "
                    "folder or a previous result's");
    }
  }
  const fs::path parent = dest.has_parent_path() ? dest.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw Error(option_ + ": cannot create directory '" + parent.string() + "': " + ec.message());
  const std::string prefix = "." + leaf + ".tmp-";
  removeStaleTemporaries(parent, prefix);
  std::string pattern = (parent / (prefix + std::to_string(getpid()) + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw Error(option_ + ": cannot create a folder next to '" + destination_ + "': " + std::strerror(errno));
  temporary_ = pattern;
  registerTemporary(temporary_);
  const mode_t mask = umask(0);   // mkdtemp makes 0700; a result folder gets mkdir's mode
  umask(mask);
  chmod(temporary_.c_str(), 0777 & ~mask);
  destination_ = dest.string();
}

ResultFolder::~ResultFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
  unregisterTemporary(temporary_);
}

std::string ResultFolder::file(const std::string& name) const { return temporary_ + "/" + name; }

void ResultFolder::commit() {
  std::error_code ec;
  if (!fs::exists(destination_, ec)) {
    if (::rename(temporary_.c_str(), destination_.c_str()) != 0)
      throw Error(option_ + ": cannot move the result into '" + destination_ + "': " + std::strerror(errno));
  } else {
    // one atomic step: the new folder takes the old one's name, the old one the temporary's
    if (renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) != 0)
      throw Error(option_ + ": cannot replace '" + destination_ + "': " + std::strerror(errno));
    fs::remove_all(temporary_, ec);   // the previous result
  }
  committed_ = true;
  unregisterTemporary(temporary_);
}

}  // namespace railcar
