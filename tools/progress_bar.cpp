#include "tools/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace meshinv::cli {

ProgressBar::ProgressBar(std::string label, int total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(2) != 0) {}

void ProgressBar::update(int done, const std::string& note) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const bool finished = done >= total_;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (!finished && now - last_ < std::chrono::milliseconds(100)) return;
  } else {
    const int decile = total_ > 0 ? 10 * done / total_ : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
  }
  last_ = now;
  constexpr int kBar = 30;
  const int filled = total_ > 0 ? kBar * done / total_ : kBar;
  std::fprintf(stderr, "%s%-8s [%s%s] %d/%d %s%s", tty_ ? "\r" : "", label_.c_str(),
               std::string(size_t(filled), '#').c_str(),
               std::string(size_t(kBar - filled), '.').c_str(), done, total_, note.c_str(),
               finished || !tty_ ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace meshinv::cli
