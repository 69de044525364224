#include "apps/seasweep/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace seasweep::apps {
namespace {

// At most 10 redraws a second on a terminal; a log line every 10 s otherwise.
constexpr std::chrono::milliseconds kRedraw{100};
constexpr std::chrono::seconds kLogInterval{10};

std::string duration(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, static_cast<int>(s) % 3600 / 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, Verbosity verbosity)
    : label_(std::move(label)),
      verbosity_(verbosity),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(std::size_t done, std::size_t total) {
  done_ = done;
  total_ = total;
  if (verbosity_ == Verbosity::quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const bool last = done == total;
  if (!last &&
      now - last_draw_ < (tty_ ? std::chrono::duration_cast<std::chrono::milliseconds>(kRedraw)
                               : std::chrono::duration_cast<std::chrono::milliseconds>(kLogInterval))) {
    return;
  }
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total - done) / rate : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu  %.2f/s  ETA %s ", label_.c_str(), filled,
                 "##############################", kWidth - filled, "", done, total, rate,
                 duration(eta).c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s: %zu/%zu conditions, %.2f/s, ETA %s\n", label_.c_str(), done, total, rate,
                 duration(eta).c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace seasweep::apps
