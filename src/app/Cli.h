#pragma once
namespace railcar::app {
/// The railcar command line (run, static, bench); returns the process exit code.
/// Errors go to stderr with a non-zero exit code.
int runCli(int argc, char** argv);
}  // namespace railcar::app
