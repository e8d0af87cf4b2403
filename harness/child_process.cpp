#include "child_process.h"

#include <fcntl.h>
#include <malloc.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace umvr {
namespace {

std::string tailOf(const std::string& path, std::size_t maxBytes = 2000) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  if (s.size() > maxBytes) s = "..." + s.substr(s.size() - maxBytes);
  return s;
}

std::string lastLine(const std::string& text) {
  std::string s = text;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  const auto nl = s.find_last_of("\r\n");
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

std::atomic<int> gInterrupt{0};

void onInterrupt(int sig) { gInterrupt.store(sig); }

}  // namespace

void catchInterrupts() {
  struct sigaction sa{};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

int interruptSignal() { return gInterrupt.load(); }

bool ChildResult::outOfMemory() const {
  for (const char* s : {"out of memory", "bad_alloc", "Resource temporarily unavailable", "Cannot allocate memory"})
    if (outputTail.find(s) != std::string::npos) return true;
  return false;
}

std::string ChildResult::failureReason(const ChildLimits& limits) const {
  if (!started) return "could not start: " + error;
  if (timedOut) {
    std::ostringstream s;
    s << "timed out after " << limits.timeLimitSeconds << " s (killed)";
    return s.str();
  }
  if (interrupted)
    return "interrupted: the matrix caught signal " + std::to_string(interruptSignal) + " (" +
           strsignal(interruptSignal) + ") and ended the cell";
  const std::string line = lastLine(outputTail);
  std::string s;
  if (!exited) {
    s = "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  } else {
    if (exitCode == 0) return "";
    s = "exit status " + std::to_string(exitCode);
  }
  if (!line.empty()) s += ": " + line;
  if (limits.memoryLimitBytes) {
    const std::string limit = "the memory limit of " + std::to_string(limits.memoryLimitBytes) + " B";
    // Under RLIMIT_AS an allocation fails: bad_alloc, a thread without a stack (abort in a
    // library's initialiser), or a crash of code that did not check.
    if (outOfMemory()) return "out of memory under " + limit + " (" + s + ")";
    if (!exited && (signal == SIGSEGV || signal == SIGABRT || signal == SIGKILL || signal == SIGBUS))
      return s + "; possibly out of memory under " + limit;
  }
  return s;
}

ChildResult runChild(const std::vector<std::string>& argv, const ChildLimits& limits, const std::string& logPath) {
  using Clock = std::chrono::steady_clock;
  ChildResult r;
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const int logFd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (logFd < 0) {
    r.error = logPath + ": " + std::strerror(errno);
    return r;
  }
  const auto t0 = Clock::now();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    r.error = std::string("fork: ") + std::strerror(errno);
    close(logFd);
    return r;
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec. Lead a process group of its own (so a
    // time-out or an interrupt reaches valgrind and any grandchild) and die with the parent.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);  // the parent died before prctl
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    dup2(logFd, STDOUT_FILENO);
    dup2(logFd, STDERR_FILENO);
    const int devNull = open("/dev/null", O_RDONLY);
    if (devNull >= 0) dup2(devNull, STDIN_FILENO);
    if (limits.memoryLimitBytes) {
      rlimit rl{rlim_t(limits.memoryLimitBytes), rlim_t(limits.memoryLimitBytes)};
      setrlimit(RLIMIT_AS, &rl);
    }
    if (limits.cpu >= 0 && limits.cpu < CPU_SETSIZE) {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(limits.cpu, &one);
      sched_setaffinity(0, sizeof one, &one);
    }
    execv(cargv[0], cargv.data());
    const char msg[] = "umvr matrix: execv failed\n";
    (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(127);
  }
  close(logFd);
  setpgid(pid, pid);  // also here, so that no kill below can come before the child's own call
  r.started = true;
  int status = 0;
  rusage usage{};
  Clock::time_point interruptedAt;
  for (;;) {
    const pid_t w = wait4(pid, &status, WNOHANG, &usage);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      r.started = false;
      r.error = std::string("wait4: ") + std::strerror(errno);
      return r;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (limits.timeLimitSeconds > 0 && elapsed > limits.timeLimitSeconds && !r.timedOut) {
      r.timedOut = true;
      kill(-pid, SIGKILL);
    }
    if (const int sig = gInterrupt.load(); sig && !r.interrupted) {
      r.interrupted = true;
      r.interruptSignal = sig;
      interruptedAt = Clock::now();
      kill(-pid, SIGTERM);
    } else if (r.interrupted && Clock::now() - interruptedAt > std::chrono::seconds(2)) {
      kill(-pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 1 ? 2 : 20));
  }
  kill(-pid, SIGKILL);  // whatever of its group is left (a background grandchild)
  r.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.peakRssBytes = std::uint64_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
  if (WIFEXITED(status)) {
    r.exited = true;
    r.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  r.outputTail = tailOf(logPath);
  return r;
}

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

std::uint64_t selfPeakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::uint64_t(u.ru_maxrss) * 1024;
}

bool resetPeakRss() {
  malloc_trim(0);
  std::ofstream refs("/proc/self/clear_refs");
  refs << "5";
  refs.flush();
  return bool(refs);
}

}  // namespace umvr
