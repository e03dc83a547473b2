#include "core/DataDirectory.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>
#include <vector>

namespace railcar {

namespace fs = std::filesystem;

namespace {

/// The folders of the binaries to start from: the one this function is linked into (dladdr),
/// then the running program (/proc/self/exe).
std::vector<fs::path> binaryFolders() {
  std::vector<fs::path> out;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&binaryFolders), &info) != 0 && info.dli_fname != nullptr) {
    const fs::path p = fs::canonical(info.dli_fname, ec);
    if (!ec) out.push_back(p.parent_path());
  }
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (!ec && (out.empty() || exe.parent_path() != out.front())) out.push_back(exe.parent_path());
  return out;
}

}  // namespace

std::string dataDirectory() {
  static const std::string dir = [] {
    std::error_code ec;
    for (const fs::path& start : binaryFolders())
      for (fs::path p = start;; p = p.parent_path()) {
        const fs::path candidate = p / "share" / "railcar";
        if (fs::is_directory(candidate / "models", ec)) return candidate.string();
        if (p == p.parent_path()) break;
      }
    return std::string();
  }();
  return dir;
}

}  // namespace railcar
