// Driving the ryanrender binary from end-to-end tests: run it with arguments, capture its
// output and exit code, and give each test a fresh scratch folder.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>

namespace ryan::test {

struct RunResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

// Single-quotes `s` for /bin/sh.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
inline std::string q(const std::filesystem::path& p) { return quote(p.string()); }

// Runs the shell command `command` (already quoted), stdin closed, stderr into the output.
inline RunResult runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1 </dev/null";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// Runs `ryanrender ARGS` (ARGS already quoted), stdin closed, stderr into the output.
inline RunResult runCli(const std::string& args) {
  return runCommand(quote(RYAN_CLI) + " " + args);
}

// The exit code, and the output into `output` when given.
inline int runCli(const std::string& args, std::string* output) {
  RunResult r = runCli(args);
  if (output) *output = r.output;
  return r.exitCode;
}

// A fresh, empty folder named after the running test.
inline std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("ryan-e2e-") + info->test_suite_name() + "-" + info->name();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ryan::test
