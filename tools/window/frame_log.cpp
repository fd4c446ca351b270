#include "window/frame_log.h"
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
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

std::vector<LoggedFrame> readFrameLog(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
    std::vector<LoggedFrame> frames;
    std::string line;
    std::getline(in, line);  // the header
    for (int number = 2; std::getline(in, line); ++number) {
        LoggedFrame f;
        // Each search starts after the previous tab only once that tab was found: from npos,
        // npos + 1 wraps to 0 and would find the first tab again.
        const size_t a = line.find('\t');
        const size_t b = a == std::string::npos ? a : line.find('\t', a + 1);
        const size_t c = b == std::string::npos ? b : line.find('\t', b + 1);
        if (c == std::string::npos) throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed line");
        f.frame = std::atoi(line.c_str());
        f.presentMs = std::strtod(line.c_str() + a + 1, nullptr);
        f.frameMs = std::strtod(line.c_str() + b + 1, nullptr);
        f.inputs = line.substr(c + 1);
        frames.push_back(f);
    }
    return frames;
}

}  // namespace tp3w
