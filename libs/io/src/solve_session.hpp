#pragma once
// One `trajkit solve` as the user sees it in the terminal: a progress line and Ctrl-C.
//  * Unless quiet, a line on stderr every two seconds once the solve has run for two:
//    "trajkit: solving NAME: 6.0 s elapsed, 41 % done, about 9 s left" (the fraction is the
//    solver's reportProgress(); without one, the elapsed time alone).
//  * SIGINT / SIGTERM while solving end the process at once with exit code 128 + signal and
//    "trajkit: interrupted, nothing written": the results are held in memory until the solve
//    has succeeded (Output), so no output directory or file exists yet. While the results are
//    written the signals are held back, and a signal that came meanwhile ends the process
//    right after the complete output.
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <string>
#include <thread>

namespace trajkit::io {

class SolveSession {
 public:
  SolveSession(std::string name, bool quiet);
  ~SolveSession();
  SolveSession(const SolveSession&) = delete;
  SolveSession& operator=(const SolveSession&) = delete;

  /// Around Output::write: hold SIGINT/SIGTERM back, then let a pending one end the process.
  void beginWriting();
  void endWriting();

 private:
  void report();

  std::string name_;
  struct sigaction previousInt_ {}, previousTerm_ {};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool writing_ = false;
  std::thread reporter_;
};

}  // namespace trajkit::io
