// Progress of a sweep on stderr: runs done of total, rate, ETA and failures. On a terminal
// one line redrawn in place (at most 10 times a second); elsewhere (a log file, CI) a plain
// line every 10 % of the runs and at the end, so logs stay short.
#pragma once

#include <mutex>
#include <ostream>

#include "core/stopwatch.h"

namespace trajlab {

class SweepProgress {
 public:
  // `total` runs to do now (after resume and filter); `redraw`: terminal mode.
  SweepProgress(std::ostream& out, int total, bool redraw);

  // One run finished (thread-safe).
  void RunDone(bool success);
  // The final line (newline-terminated in both modes).
  void Finish();

  // "[ 12/200]   6.0%  3.1 runs/s  ETA 1:01  failed 2".
  static std::string Line(int done, int total, int failed, double elapsed_s);

 private:
  void Print(bool final_line);

  std::mutex mutex_;
  std::ostream& out_;
  const int total_;
  const bool redraw_;
  int done_ = 0;
  int failed_ = 0;
  int next_plain_ = 0;       // plain mode: print when done_ reaches this
  double last_draw_s_ = -1.0;
  Stopwatch watch_;
};

}  // namespace trajlab
