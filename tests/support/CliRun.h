/// \file CliRun.h
/// Runs the cgrasp command line from a test: exit code, stdout and stderr. stderr goes
/// to a file of its own (mkstemp), so that parallel `ctest -j` runs never share one.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/TempFiles.h"

namespace cgrasp::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

/// Runs `cgrasp ARGS` (ARGS as a shell would split them). With `timeout_seconds` > 0 a
/// run that takes longer is killed and its code is 124 (coreutils' timeout).
inline CliResult runCli(const std::string& args, int timeout_seconds = 0) {
  const std::string err_path = uniqueTempFile("cgrasp_stderr", ".txt");
  const std::string limit =
      timeout_seconds > 0 ? "timeout " + std::to_string(timeout_seconds) + " " : "";
  const std::string cmd = limit + std::string(CGRASP_CLI) + " " + args + " 2>" + err_path;
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + cmd);
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path);
  std::stringstream text;
  text << e.rdbuf();
  r.err = text.str();
  std::filesystem::remove(err_path);
  return r;
}

}  // namespace cgrasp::test
