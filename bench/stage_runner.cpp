// Child-process stage runner of the pipeline (posix_spawn + wait4).
#include "stage_runner.hpp"

#include <cerrno>
#include <chrono>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace roadvib::pipeline {

std::filesystem::path executable_dir() { return std::filesystem::read_symlink("/proc/self/exe").parent_path(); }

StageRun run_stage(const std::string& name, const std::filesystem::path& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& log, const std::function<void(double)>& tick) {
  std::vector<std::string> argv_s{exe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + exe.string());
  int status = 0;
  rusage ru{};
  // Poll (WNOHANG) so that the caller can show the elapsed time; 50 ms steps keep short stages short.
  for (int n = 0;; ++n) {
    const pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w < 0 && errno == EINTR) continue;
    if (w == pid || w < 0) break;
    usleep(50000);
    if (tick && n % 20 == 19) tick(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  StageRun r{name, WIFEXITED(status) ? WEXITSTATUS(status) : 128, 0, double(ru.ru_maxrss) / 1024.0};
  r.cpu_seconds = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace roadvib::pipeline
