#include "window/frame_log.h"
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tp3w {

FrameLog::FrameLog(const std::string& path, Clock::time_point opened) : opened_(opened) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("--frame-log " + path + ": cannot write: " + std::strerror(errno));
    std::fprintf(file_, "frame\tpresent_ms\tframe_ms\tinputs\n");
}

FrameLog::~FrameLog() {
    if (file_) std::fclose(file_);
}

void FrameLog::input(const std::string& token) {
    if (!file_) return;
    if (!pending_.empty()) pending_ += ' ';
    pending_ += token;
}

void FrameLog::presented(int frame, Clock::time_point drawStart) {
    if (!file_) return;
    const Clock::time_point now = Clock::now();
    const double presentMs = std::chrono::duration<double, std::milli>(now - opened_).count();
    const double frameMs = std::chrono::duration<double, std::milli>(now - drawStart).count();
    // Flushed per line: a run that freezes or is killed still shows where.
    std::fprintf(file_, "%d\t%.3f\t%.3f\t%s\n", frame, presentMs, frameMs, pending_.c_str());
    std::fflush(file_);
    pending_.clear();
}

}  // namespace tp3w
