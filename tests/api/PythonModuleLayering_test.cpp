// The Python module (python/src/) is a user of the public library only (docs/python.md): it
// includes headers of include/railcar/ and links railcar::railcar, never the commands (src/app/).
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "TestPaths.h"

namespace {

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PythonModuleLayering, IncludesOnlyThePublicApiAndLinksOnlyTheLibrary) {
  const std::regex quoted_include(R"re(#include\s+"([^"]+)")re");
  int files = 0, includes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RAILCAR_SOURCE_DIR "/python/src")) {
    const std::string text = fileText(entry.path());
    ++files;
    for (std::sregex_iterator it(text.begin(), text.end(), quoted_include), end; it != end; ++it) {
      ++includes;
      EXPECT_EQ((*it)[1].str().rfind("railcar/", 0), 0u) << entry.path() << " includes " << (*it)[1];
    }
  }
  EXPECT_GE(files, 1);
  EXPECT_GE(includes, 1);
  const std::string cmake = fileText(RAILCAR_SOURCE_DIR "/python/CMakeLists.txt");
  EXPECT_NE(cmake.find("target_link_libraries(_railcar PRIVATE railcar::railcar)"), std::string::npos);
  EXPECT_EQ(cmake.find("railcar_core"), std::string::npos);
  EXPECT_EQ(cmake.find("railcar_app"), std::string::npos);
}

}  // namespace
