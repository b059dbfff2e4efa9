// Starting one of the project's programs as a child process for the tests that signal it: its stdout and
// stderr into a log file, optionally in a process group of its own, and its exit status as one number.
#pragma once

#include <fcntl.h>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace roadvib::test {

/// Forks and runs `exe` with `args` (not counting argv[0]), stdout and stderr into `log`; with own_group, the
/// child leads a process group of its own (so that a signal to the group reaches everything it starts).
/// Returns the child's PID.
inline pid_t spawn_logged(const std::string& exe, std::vector<std::string> args, const std::filesystem::path& log,
                          bool own_group = false) {
  args.insert(args.begin(), exe);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (own_group) ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1), ::dup2(fd, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  if (own_group) ::setpgid(pid, pid);  // also from the parent: the group exists before either goes on
  return pid;
}

/// A waitpid status as the exit code, or minus the signal that ended the process.
inline int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status); }

}  // namespace roadvib::test
