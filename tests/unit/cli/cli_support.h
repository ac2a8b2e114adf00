// Running the `cuik` binary from tests: a command runner and a fixture with a scratch folder.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace cuik {

namespace fs = std::filesystem;
inline const std::string kCuik = std::string(CUIK_BINARY_DIR) + "/client/cuik";

/// What a command printed and returned.
struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `cuik args`, capturing stdout and stderr together.
inline CommandRun Cuik(const std::string& args) {
  CommandRun r;
  FILE* p = popen((kCuik + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// A test with its own scratch folder (removed afterwards).
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cuik_cli_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string CopyExample(const std::string& name) {
    for (const char* ext : {".cuik", ".param"})
      fs::copy_file(std::string(CUIK_SOURCE_DIR) + "/examples/" + name + "/" + name + ext, dir_ / (name + ext));
    return (dir_ / name).string();
  }
  fs::path dir_;
};

}  // namespace cuik
