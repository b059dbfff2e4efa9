// call_stage: output redirection to the log, a progress thread, time and memory of one in-process stage.
#include "stage_call.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <malloc.h>
#include <mutex>
#include <optional>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"
#include "roadvib/common/schema.hpp"

namespace roadvib::pipeline {

namespace {

/// VmHWM of /proc/self/status, MB (0 where unavailable).
double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

bool reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return bool(f);
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Restores stdout and stderr on scope exit.
struct Redirect {
  int out = -1, err = -1;
  Redirect(const std::filesystem::path& log) {
    std::cout.flush(), std::cerr.flush();
    std::fflush(stdout), std::fflush(stderr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) throw std::runtime_error("cannot open the log " + log.string());
    out = ::dup(1), err = ::dup(2);
    ::dup2(fd, 1), ::dup2(fd, 2);
    ::close(fd);
  }
  ~Redirect() {
    std::cout.flush(), std::cerr.flush();
    std::fflush(stdout), std::fflush(stderr);
    ::dup2(out, 1), ::dup2(err, 2);
    ::close(out), ::close(err);
  }
};

std::string tail_of(const std::filesystem::path& log, std::size_t n) {
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  return text.substr(text.size() > n ? text.size() - n : 0);
}

}  // namespace

StageRun call_stage(const std::string& name, const std::filesystem::path& log, const std::string& progress,
                    const std::function<void()>& body) {
  StageRun r;
  r.name = name;
  // glibc raises its mmap threshold when a large block is freed, so after one stage freed its arrays the
  // next stage's large arrays would come from the heap instead of mappings of their own (as in a process of
  // its own), which the quick validation run measured as slower stepping. A fixed threshold (glibc's
  // initial 128 KiB) keeps each stage's large arrays in their own mappings.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  const double hwm0 = peak_rss_mb();
  r.peak_is_growth = !reset_peak_rss();
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  std::exception_ptr failure;
  {
    Redirect redirect(log);
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    const int tty = isatty(redirect.out) ? redirect.out : -1;
    std::thread ticker([&] {
      std::unique_lock lock(m);
      while (!cv.wait_for(lock, std::chrono::seconds(1), [&] { return done; }))
        if (tty >= 0) {
          const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const std::string s = fmt::format("\r{} {:.0f} s", progress, t);
          if (::write(tty, s.data(), s.size()) < 0) break;
        }
    });
    try {
      body();
    } catch (...) {
      failure = std::current_exception();
    }
    {
      std::lock_guard lock(m);
      done = true;
    }
    cv.notify_all();
    ticker.join();
    if (tty >= 0) {
      const std::string s = "\r" + progress;
      if (::write(tty, s.data(), s.size()) < 0) { /* the terminal went away: nothing to restore */ }
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = cpu_seconds() - cpu0;
  r.peak_memory_mb = r.peak_is_growth ? std::max(0.0, peak_rss_mb() - hwm0) : peak_rss_mb();
  if (failure) {
    r.exit_code = 1;
    std::string what;
    std::optional<InputError> input;
    try {
      std::rethrow_exception(failure);
    } catch (const Interrupted&) {
      std::printf(" interrupted\n");
      std::fflush(stdout);
      throw;  // an interrupt is not the stage's failure: the program stops as interrupted
    } catch (const InputError& e) {
      input = e, r.exit_code = 2;
    } catch (const std::exception& e) {
      what = e.what();
    }
    std::printf(" FAILED\n");
    std::fflush(stdout);
    std::fprintf(stderr, "%s\n", tail_of(log, 3000).c_str());
    // Bad input keeps its file, line and item (as the stage named it), the stage and the log added.
    if (input) throw InputError(input->item(), message_of(*input) + " (" + name + "; log: " + log.string() + ")",
                                input->file(), input->line());
    throw std::runtime_error(name + ": " + what + " (log: " + log.string() + ")");
  }
  return r;
}

}  // namespace roadvib::pipeline
