// One run of the key table in a process of its own (tp3 --bench): a fresh Mesa, LLVM and
// driver state, so that nothing a run left in memory makes the next "cold" run warm.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tp3w {

struct ChildResult {
    int exitCode = -1;  // -1: it did not exit (signal, timeout, or it could not start)
    int signal = 0;     // the signal that ended it, 0 if none
    bool timedOut = false;
    double seconds = 0;  // wall time
};

// Runs argv (argv[0] the executable's path) with this process's environment plus `env`
// (NAME, VALUE; it overrides a variable of the same name, for the child only), its stdout and
// stderr into outputPath. Waits at most timeoutS seconds, then kills it (SIGKILL) and reaps
// it. Throws std::runtime_error when it cannot fork or open outputPath.
ChildResult runChild(const std::vector<std::string>& argv,
                     const std::vector<std::pair<std::string, std::string>>& env,
                     const std::string& outputPath, double timeoutS);

// "exit 0", "exit 3", "killed by signal 11 (Segmentation fault)", "timed out after 60 s (killed)".
std::string describeChild(const ChildResult& r);

// A folder of its own under $TMPDIR (or /tmp), named prefix-XXXXXX, removed with everything in
// it however the bench ends. Throws std::runtime_error when it cannot be made.
struct TempFolder {
    std::filesystem::path path;
    explicit TempFolder(const std::string& prefix);
    ~TempFolder();
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
};

// The last `lines` lines of a text file ("" if it cannot be read).
std::string tailOfFile(const std::string& path, int lines);

}  // namespace tp3w
