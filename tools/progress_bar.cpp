#include "tools/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace meshinv::cli {

ProgressBar::ProgressBar(std::string label, int total, bool quiet)
    : ProgressBar(Style::counted, std::move(label), total, quiet) {}

ProgressBar::ProgressBar(Style style, std::string label, int total, bool quiet)
    : style_(style),
      label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      tty_(::isatty(2) != 0) {}

ProgressBar ProgressBar::for_phases(bool quiet, bool json) {
  return ProgressBar(json ? Style::json : Style::phases, "", 0, quiet);
}

void ProgressBar::update(int done, const std::string& note) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  draw(done, note);
}

void ProgressBar::operator()(const inversion::Progress& p) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (style_ == Style::json) {
    const nlohmann::ordered_json line = {
        {"phase", p.phase}, {"step", p.step}, {"steps", p.steps}, {"loss", p.loss}};
    std::cout << line.dump() << "\n" << std::flush;
    return;
  }
  label_ = p.phase;
  total_ = p.steps;
  char loss[32];
  std::snprintf(loss, sizeof loss, "loss %.5g", p.loss);
  draw(p.step, loss);
}

void ProgressBar::draw(int done, const std::string& note) {
  const bool finished = done >= total_;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (!finished && now - last_ < std::chrono::milliseconds(100)) return;
  } else if (style_ == Style::phases) {
    if (!finished) return;  // logs get one line per phase
  } else {
    const int decile = total_ > 0 ? 10 * done / total_ : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
  }
  last_ = now;
  constexpr int kBar = 30;
  const int filled = total_ > 0 ? kBar * done / total_ : kBar;
  // A phase's counts are padded: its bar is redrawn in place as the steps grow.
  char count_text[32];
  if (style_ == Style::phases) {
    std::snprintf(count_text, sizeof count_text, "%4d/%-4d", done, total_);
  } else {
    std::snprintf(count_text, sizeof count_text, "%d/%d", done, total_);
  }
  std::fprintf(stderr, "%s%-8s [%s%s] %s %s%s", tty_ ? "\r" : "", label_.c_str(),
               std::string(size_t(filled), '#').c_str(),
               std::string(size_t(kBar - filled), '.').c_str(), count_text, note.c_str(),
               finished || !tty_ ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace meshinv::cli
