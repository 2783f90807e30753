#pragma once
/// Runs the pericontact executable inside a fresh folder per test (shared by the CLI suites).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_fixture {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string example(const std::string& name) {
  return std::string(PERICONTACT_SOURCE_DIR) + "/examples/" + name;
}

/// Each test runs the executable inside its own empty folder.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("pericontact_cli_" + std::string(test->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  /// Runs `pericontact <arguments>` in the test folder; arguments are passed to the shell.
  Outcome run(const std::string& arguments) const { return run_in(".", arguments); }

  /// The same from the sub-folder `where` of the test folder, after the shell commands
  /// `before` (e.g. "ulimit -f 100;").
  Outcome run_in(const std::string& where, const std::string& arguments,
                 const std::string& before = "") const {
    const fs::path out = folder_ / "stdout.txt";
    const fs::path err = folder_ / "stderr.txt";
    const std::string command = "cd '" + (folder_ / where).string() + "' && " + before + " '" +
                                PERICONTACT_EXE + "' " + arguments + " > '" + out.string() +
                                "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    Outcome result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    return result;
  }

  void write(const std::string& name, const std::string& content) const {
    std::ofstream(folder_ / name) << content;
  }
  const fs::path& folder() const { return folder_; }

 private:
  fs::path folder_;
};

}  // namespace cli_fixture
