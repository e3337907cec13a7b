#include "solve_session.hpp"

#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "trajkit/core/progress.hpp"

namespace trajkit::io {
namespace {

volatile std::sig_atomic_t written = 0;

void onSignal(int signal) {
  // async-signal-safe: write(2) and _exit only
  static const char computing[] = "\ntrajkit: interrupted, nothing written\n";
  static const char after[] = "\ntrajkit: interrupted after the results were written\n";
  if (written) (void)!write(STDERR_FILENO, after, sizeof after - 1);
  else (void)!write(STDERR_FILENO, computing, sizeof computing - 1);
  _exit(128 + signal);
}

sigset_t interruptSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

SolveSession::SolveSession(std::string name, bool quiet) : name_(std::move(name)) {
  written = 0;
  resetProgress();
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
  if (quiet) return;
  // The reporter thread never takes the signals (it inherits the blocked mask).
  const sigset_t set = interruptSignals();
  sigset_t old;
  pthread_sigmask(SIG_BLOCK, &set, &old);
  reporter_ = std::thread([this] { report(); });
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

SolveSession::~SolveSession() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  if (reporter_.joinable()) reporter_.join();
  if (writing_) endWriting();  // Output::write threw
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

void SolveSession::beginWriting() {
  const sigset_t set = interruptSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  writing_ = true;
}

void SolveSession::endWriting() {
  written = 1;
  writing_ = false;
  const sigset_t set = interruptSignals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

void SolveSession::report() {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  for (Clock::time_point next = start + std::chrono::seconds(2);; next += std::chrono::seconds(2)) {
    if (wake_.wait_until(lock, next, [this] { return done_; })) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double fraction = currentProgress();
    if (fraction > 0)
      std::fprintf(stderr, "trajkit: solving %s: %.1f s elapsed, %.3g %% done, about %.0f s left\n", name_.c_str(), elapsed,
                   100 * fraction, elapsed * (1 - fraction) / fraction);
    else
      std::fprintf(stderr, "trajkit: solving %s: %.1f s elapsed\n", name_.c_str(), elapsed);
  }
}

}  // namespace trajkit::io
