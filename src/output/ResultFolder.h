#pragma once
// A command's result folder, written completely or not at all (docs/reliability.md "Atomic
// results"). The files go into a fresh temporary folder next to the destination (same file
// system, `.NAME.tmp-PID-XXXXXX`); commit() then puts the whole folder in place with one
// rename (an atomic exchange, renameat2 RENAME_EXCHANGE, when a previous result is there, whose
// files are then removed). A failure, SIGINT or SIGTERM before commit() leaves the previous
// result as it was and removes the temporary folder (with removeResultTemporariesOnSignals(), the
// CLI's); after a SIGKILL the next command writing next to it removes it (its process is gone).
//
// A destination holding anything but a command's own result files is refused before the run
// (a result replaces the whole folder: `--out .` must not remove a user's files).
#include <string>
#include <vector>

namespace railcar {

/// "out/PREFIXNAME" with NAME reduced to [A-Za-z0-9._-] (others -> '_', no leading '.', at most
/// 100 characters, "unnamed" if empty): a scenario name never leads outside out/ (issue 15).
std::string defaultOutputFolder(const std::string& prefix, const std::string& scenario_name);

/// What a result folder of `railcar run`, `sweep` and `compare` may hold (plots/: --plot).
inline std::vector<std::string> runFolderEntries() { return {"timeseries.csv", "summary.json", "plots"}; }
inline std::vector<std::string> sweepFolderEntries() { return {"sweep.csv", "sweep.json", "plots"}; }
inline std::vector<std::string> compareFolderEntries(const std::string& a, const std::string& b) {
  return {"compare.json", "compare.csv", "plots", a, b};
}

/// Installs handlers of SIGINT, SIGTERM and SIGHUP that remove the temporary folders of the
/// ResultFolders not yet committed and end the process: for a program (the CLI calls it at
/// start). A library user's own handlers stay (Python's Ctrl-C is KeyboardInterrupt, whose
/// unwinding removes the folders as any exception does).
void removeResultTemporariesOnSignals();

class ResultFolder {
 public:
  /// `option` names the folder in messages ("": spellInput("out"), the CLI's "--out"); `entries`
  /// are the names a result of this command may hold (files or folders); an existing
  /// destination must hold no others.
  ResultFolder(std::string destination, std::vector<std::string> entries, std::string option = "");
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  /// The path of `name` inside the temporary folder.
  std::string file(const std::string& name) const;
  /// Moves the temporary folder into place (throws railcar::Error on failure; nothing changed).
  void commit();
  const std::string& destination() const { return destination_; }

 private:
  std::string destination_;
  std::string temporary_;
  std::string option_;
  bool committed_ = false;
};

}  // namespace railcar
