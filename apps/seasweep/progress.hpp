#pragma once
// Progress of long work on stderr: a redrawn bar with count, rate and ETA on a terminal, plain
// periodic log lines otherwise.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace seasweep::apps {

enum class Verbosity { quiet, normal, verbose };

class Progress {
 public:
  Progress(std::string label, Verbosity verbosity);
  // Called after each finished item (from one thread at a time).
  void update(std::size_t done, std::size_t total);
  // Ends the bar's line.
  void finish();

 private:
  std::string label_;
  Verbosity verbosity_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::size_t done_ = 0, total_ = 0;
  bool drawn_ = false;
};

}  // namespace seasweep::apps
