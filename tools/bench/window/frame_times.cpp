#include "bench/window/frame_times.h"
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace tp3w {
namespace {

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string ms(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f ms", v);
    return buf;
}

}  // namespace

FrameTimes::FrameTimes(const std::string& logPath) {
    if (!logPath.empty()) {
        log_ = std::fopen(logPath.c_str(), "w");
        if (!log_) throw std::runtime_error(logPath + ": cannot write: " + std::strerror(errno));
        std::fprintf(log_, "# frame ms inputs-since-the-previous-frame\n");
    }
    start();
}

FrameTimes::~FrameTimes() {
    if (log_) std::fclose(log_);
}

void FrameTimes::start() { lastEnd_ = nowSeconds(); }

void FrameTimes::input(const std::string& what) {
    if (!pending_.empty()) pending_ += ' ';
    pending_ += what;
}

double FrameTimes::median() const {
    if (low_.empty()) return 0.0;
    return low_.size() > high_.size() ? low_.top() : 0.5 * (low_.top() + high_.top());
}

void FrameTimes::push(double v) {
    if (low_.empty() || v <= low_.top()) {
        low_.push(v);
    } else {
        high_.push(v);
    }
    // Balanced: low_ holds as many as high_, or one more.
    if (low_.size() > high_.size() + 1) {
        high_.push(low_.top());
        low_.pop();
    } else if (high_.size() > low_.size()) {
        low_.push(high_.top());
        high_.pop();
    }
}

std::optional<std::string> FrameTimes::presented(int frame, const tp3::State& s, Check check) {
    const double end = nowSeconds();
    const double frameMs = 1000.0 * (end - lastEnd_);
    lastEnd_ = end;
    const std::string inputs = pending_.empty() ? "-" : pending_;
    pending_.clear();
    if (log_) {
        std::fprintf(log_, "%d %.2f %s\n", frame, frameMs, inputs.c_str());
        std::fflush(log_);  // a stalled run shows where it is
    }
    history_.push_back({frame, frameMs, inputs});
    if (int(history_.size()) > kHistory + 1) history_.pop_front();
    states_.emplace_back(frame, s);
    if (states_.size() > 3) states_.pop_front();
    if (check == Check::None) return std::nullopt;
    const double baseline = median();
    std::string report;
    if (check == Check::Reload) {
        if (frameMs > worstReloadMs_) {
            worstReloadMs_ = frameMs;
            worstReloadFrame_ = frame;
        }
        if (frameMs <= kReloadStallMs) return std::nullopt;
        report = "soak: stall at frame " + std::to_string(frame) + ", a shader reload: " + ms(frameMs) +
                 " (the limit for a reload is 10 s)\n";
    } else {
        // Against the frames before it: a stall must not raise its own baseline.
        const bool haveBaseline = checked_ >= kMedianFrames;
        ++checked_;
        push(frameMs);
        if (frameMs > worstMs_) {
            worstMs_ = frameMs;
            worstFrame_ = frame;
        }
        if (frameMs <= kStallMs || (haveBaseline && frameMs <= kStallFactor * baseline)) return std::nullopt;
        report = "soak: stall at frame " + std::to_string(frame) + ": " + ms(frameMs) + " (median so far " +
                 ms(baseline) + "; the limit is the larger of 1 s and 50 times the median)\n";
    }
    report += "soak: the frames up to it (frame, time, inputs since the previous frame):";
    for (const Line& l : history_) report += "\n  " + std::to_string(l.frame) + "  " + ms(l.ms) + "  " + l.inputs;
    return report;
}

std::string FrameTimes::summary() const {
    if (checked_ == 0) return "no frame after the warm-up";
    return "median frame " + ms(median()) + ", worst frame " + std::to_string(worstFrame_) + ": " + ms(worstMs_) +
           " (" + std::to_string(checked_) + " frames after the warm-up)" +
           (worstReloadMs_ < 0 ? std::string()
                               : "; worst reload frame " + std::to_string(worstReloadFrame_) + ": " + ms(worstReloadMs_));
}

}  // namespace tp3w
