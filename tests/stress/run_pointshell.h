#pragma once
// Runs the pointshell executable from a test (fork and exec, no shell): start() returns its pid.
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ps::test {

// Starts `pointshell --quiet script args...` with the extra environment entries ("NAME=value").
inline pid_t start_pointshell(const std::string& script, const std::vector<std::string>& args,
                              const std::vector<std::string>& env = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<const char*> argv = {POINTSHELL_EXE, "--quiet", script.c_str()};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    execv(POINTSHELL_EXE, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  return pid;
}

// The wait status of the process.
inline int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ps::test
