// One child process with limits, measured from the parent (ARCHITECTURE.md §5): peak RSS comes from
// wait4's ru_maxrss, never from inside a long-lived process. The child leads its own process
// group, which is killed as a whole on a time-out and after the child ends, and it dies with
// the parent (PR_SET_PDEATHSIG), so that no valgrind or grandchild outlives the matrix.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace umvr {

struct ChildLimits {
  double timeLimitSeconds = 0;     // 0 = none; killed with SIGKILL when exceeded
  std::uint64_t memoryLimitBytes = 0;  // 0 = none; RLIMIT_AS in the child
  int cpu = -1;                        // >= 0: the child runs on this CPU only
};

struct ChildResult {
  bool started = false;    // fork/exec worked
  bool exited = false;     // exited normally (exitCode valid)
  int exitCode = -1;
  int signal = 0;          // the signal that ended it, when !exited
  bool timedOut = false;
  bool interrupted = false;  // the parent caught `interruptSignal` and ended the child
  std::uint64_t peakRssBytes = 0;  // ru_maxrss of the child (and children it waited for)
  double wallSeconds = 0;
  std::string outputTail;  // last lines of stdout+stderr
  std::string error;       // why it could not start

  bool ok() const { return exited && exitCode == 0; }
  int interruptSignal = 0;
  // One line: "exit status 2: <last stderr line>", "killed by signal 11 (Segmentation fault)",
  // "timed out after 5 s", "out of memory under the limit of N B (...)", ...
  std::string failureReason(const ChildLimits& limits) const;
  // The child's output says it ran out of memory (bad_alloc, a thread without a stack, ...).
  bool outOfMemory() const;
};

// Run `argv[0]` with `argv` (execv, no shell); stdout and stderr go to `logPath` (kept).
ChildResult runChild(const std::vector<std::string>& argv, const ChildLimits& limits, const std::string& logPath);

// Catch SIGINT, SIGTERM and SIGHUP from now on: a running child's group then gets SIGTERM (and
// SIGKILL two seconds later), its result says interrupted, and interruptSignal() says which.
void catchInterrupts();
int interruptSignal();

// The running executable (for re-running ourselves as the child).
std::string selfExecutable();
// This process's own peak RSS (getrusage RUSAGE_SELF): informational only.
std::uint64_t selfPeakRssBytes();

// Return the heap's free memory to the system (malloc_trim) and start the peak RSS again from
// the resident set now (Linux: "5" written to /proc/self/clear_refs); the peak that wait4 and
// getrusage report after it is the peak since. False when the kernel refused the reset.
// Called by `umvr run` once the mesh is loaded: a loader's transient buffers would otherwise
// set the peak of every run (SPX: 297.6 MB load-only, 297.7 MB for VF-Ray at 512²–2048²), and
// a run's peak minus its load-only baseline would measure nothing of what it renders.
bool resetPeakRss();

}  // namespace umvr
