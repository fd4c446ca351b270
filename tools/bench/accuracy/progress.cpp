#include "bench/accuracy/progress.h"
#include <cstdio>
#if defined(_WIN32)
#include <io.h>
#define isatty _isatty
#define fileno _fileno
#else
#include <unistd.h>
#endif

namespace tp3::bench {
namespace {

std::string clock(double seconds) {
    const long s = long(seconds + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}

}  // namespace

Progress::Progress(size_t total)
    : total_(total), tty_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}

void Progress::update(size_t done, const std::string& label) {
    if (!tty_ || total_ == 0) return;
    constexpr int kBar = 30;
    const double fraction = double(done) / double(total_);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // The estimate assumes the remaining cases cost what the finished ones did on average.
    const std::string eta = done > 0 ? clock(elapsed / fraction - elapsed) : "?";
    std::string bar(size_t(fraction * kBar + 0.5), '#');
    bar.resize(kBar, '.');
    char line[256];
    std::snprintf(line, sizeof line, "[%s] %zu/%zu %3.0f%%  %s elapsed, %s left  %s", bar.c_str(), done, total_,
                  100 * fraction, clock(elapsed).c_str(), eta.c_str(), label.c_str());
    const std::string text = line;
    // Pad over what the previous line left.
    std::fprintf(stderr, "\r%s%*s", text.c_str(), int(lastWidth_ > text.size() ? lastWidth_ - text.size() : 0), "");
    std::fflush(stderr);
    lastWidth_ = text.size();
}

void Progress::note(const std::string& line) {
    if (tty_ && lastWidth_ > 0) std::fprintf(stderr, "\r%*s\r", int(lastWidth_), "");
    std::fprintf(stderr, "%s\n", line.c_str());
    lastWidth_ = 0;
}

void Progress::finish() {
    if (!tty_) return;
    update(total_, "done");
    std::fprintf(stderr, "\n");
}

}  // namespace tp3::bench
