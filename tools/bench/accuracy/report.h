// The run's outputs: every measurement as CSV, and the tables a reader needs as Markdown.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "bench/accuracy/error.h"
#include "bench/accuracy/plan.h"
#include "bench/accuracy/timing.h"

namespace tp3::bench {

struct Measurement {
    BenchCase c;
    uint64_t triangles = 0, fragments = 0;
    int frames = 0;  // timed frames
    Summary gpuMs, cpuMs;
    ErrorStats error;
};

struct RunInfo {
    std::string device;   // the Vulkan device's name
    std::string mode;     // what ran, in words
    std::string command;  // the command line
    std::string date;     // UTC
    int frames = 0, warmup = 0;
    int cpus = 0;
    int teapotReference = 0;
    double seconds = 0.0;  // the whole run's wall time
};

// The CSV's header names, in order (the ctest checks them).
const std::vector<std::string>& csvColumns();
void writeCsv(const std::string& path, const std::vector<Measurement>& rows);
void writeMarkdown(const std::string& path, const std::vector<Measurement>& rows, const RunInfo& info);

}  // namespace tp3::bench
