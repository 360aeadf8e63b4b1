#include "bench/runner/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace trajlab {

SweepProgress::SweepProgress(std::ostream& out, int total, bool redraw)
    : out_(out), total_(total), redraw_(redraw) {
  next_plain_ = std::max(1, total_ / 10);
}

std::string SweepProgress::Line(int done, int total, int failed, double elapsed_s) {
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  std::string eta = "--:--";
  if (rate > 0.0) {
    const long seconds = std::lround((total - done) / rate);
    char text[32];
    if (seconds >= 3600) {
      std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", seconds / 3600, seconds / 60 % 60,
                    seconds % 60);
    } else {
      std::snprintf(text, sizeof(text), "%ld:%02ld", seconds / 60, seconds % 60);
    }
    eta = text;
  }
  const int width = static_cast<int>(std::to_string(total).size());
  char text[160];
  std::snprintf(text, sizeof(text), "[%*d/%d] %5.1f%%  %.1f runs/s  ETA %s  failed %d", width,
                done, total, total > 0 ? 100.0 * done / total : 100.0, rate, eta.c_str(), failed);
  return text;
}

void SweepProgress::RunDone(bool success) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!success) ++failed_;
  if (redraw_) {
    const double now = watch_.Seconds();
    if (now - last_draw_s_ >= 0.1 || done_ == total_) {
      last_draw_s_ = now;
      Print(false);
    }
  } else if (done_ >= next_plain_ && done_ < total_) {
    next_plain_ += std::max(1, total_ / 10);
    Print(false);
  }
}

void SweepProgress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  Print(true);
}

void SweepProgress::Print(bool final_line) {
  const std::string line = Line(done_, total_, failed_, watch_.Seconds());
  if (redraw_) {
    out_ << "\r\033[K" << line << (final_line ? "\n" : "") << std::flush;
  } else {
    out_ << line << "\n" << std::flush;
  }
}

}  // namespace trajlab
