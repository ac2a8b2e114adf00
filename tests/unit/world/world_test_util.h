// Helpers shared by the world reader tests: parsing text, temporary folders with files, and
// error expectations written with an '@' marking the expected error position.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "diag/diagnostic.h"
#include "world/world_reader.h"

namespace cuik::world::testing {

/// Parses world text named "test.world" with default parameters.
inline World Parse(const std::string& text) { return ParseWorld(text, "test.world", Params{}); }

/// A fresh folder under the system temporary directory, removed at destruction.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("cuik_world_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  /// Writes a file (creating its folders) and returns its full path.
  std::string Write(const std::string& relative, const std::string& content) const {
    const std::filesystem::path p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  /// Full path of a file in the folder.
  std::string Path(const std::string& relative) const { return (path_ / relative).string(); }

 private:
  std::filesystem::path path_;
};

/// Removes the first '@' from text and returns its 1-based line and column.
inline std::pair<int, int> TakeMarker(std::string& text) {
  const size_t at = text.find('@');
  EXPECT_NE(at, std::string::npos) << "no '@' marker in: " << text;
  if (at == std::string::npos) return {0, 0};
  int line = 1, column = 1;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  text.erase(at, 1);
  return {line, column};
}

/// Expects parsing `marked` (as file `file`) to fail at its '@' with a message containing fragment.
inline void ExpectErrorAt(std::string marked, const std::string& fragment,
                          const std::string& file = "bad.world") {
  const auto [line, column] = TakeMarker(marked);
  try {
    ParseWorld(marked, file, Params{});
    ADD_FAILURE() << "no error for:\n" << marked;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file) << e.what();
    EXPECT_EQ(e.where().line, line) << marked << "\n" << e.what();
    EXPECT_EQ(e.where().column, column) << marked << "\n" << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos)
        << "message '" << e.message() << "' lacks '" << fragment << "'";
  }
}

/// A unit cube as OFF text (vertex i has coordinates given by the bits of i: x=1, y=2, z=4).
inline std::string CubeOff() {
  return "OFF\n8 6 12\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
         "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
}

}  // namespace cuik::world::testing
