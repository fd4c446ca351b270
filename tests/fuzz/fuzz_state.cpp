// libFuzzer target: the state-file loader on arbitrary bytes.
//
// Two ways in, both of which the programs use: the bytes as a file through loadStateFile (the
// --state path, with its duplicate-key guard), and nlohmann's parse followed by stateFromJson.
// Properties checked on every input:
//   - nothing crashes, and the only exceptions are tp3::StateError (and, for the in-memory
//     parse, nlohmann::json::exception): anything else escapes and libFuzzer reports it;
//   - what the file loader accepts, the in-memory loader accepts too, with the same State (the
//     file loader only adds the duplicate-key rejection);
//   - an accepted State passes validateState, and survives stateToJson -> stateFromJson
//     exactly (the round trip the --state-out / --state files rely on).
// Run by hand for longer: tests/fuzz/README.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "io/state_json.h"

namespace {

std::string gPath;  // the one scratch file every input is written to

void removeScratch() {
    if (gPath.empty()) return;
    std::remove(gPath.c_str());
    rmdir(gPath.substr(0, gPath.rfind('/')).c_str());
}

[[noreturn]] void broken(const char* property) {
    std::fprintf(stderr, "fuzz_state: property violated: %s\n", property);
    std::abort();  // libFuzzer saves the input as a crash
}

void writeScratch(const uint8_t* data, size_t size) {
    FILE* f = std::fopen(gPath.c_str(), "wb");
    if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
        std::perror(gPath.c_str());
        std::abort();
    }
}

std::optional<tp3::State> fromMemory(const uint8_t* data, size_t size) {
    try {
        const auto j = nlohmann::json::parse(data, data + size);
        return tp3::stateFromJson(j);
    } catch (const tp3::StateError&) {
    } catch (const nlohmann::json::exception&) {
    }
    return std::nullopt;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* tmp = std::getenv("TMPDIR");
    std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/tp3-fuzz-state-XXXXXX";
    if (!mkdtemp(dir.data())) {
        std::perror("fuzz_state: mkdtemp");
        std::abort();
    }
    gPath = dir + "/state.json";
    std::atexit(removeScratch);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::optional<tp3::State> memory = fromMemory(data, size);

    writeScratch(data, size);
    std::optional<tp3::State> file;
    try {
        file = tp3::loadStateFile(gPath);
    } catch (const tp3::StateError& e) {
        if (std::strncmp(e.what(), gPath.c_str(), gPath.size()) != 0)
            broken("a loadStateFile error names the file first");
    }

    if (file) {
        if (!memory) broken("a file loadStateFile accepts, stateFromJson accepts too");
        if (tp3::stateToJson(*file) != tp3::stateToJson(*memory))
            broken("both loaders read the same State");
    }
    if (memory) {
        try {
            tp3::validateState(*memory);
        } catch (const tp3::StateError&) {
            broken("an accepted State passes validateState");
        }
        const nlohmann::json written = tp3::stateToJson(*memory);
        tp3::State again;
        try {
            again = tp3::stateFromJson(written);
        } catch (const tp3::StateError&) {
            broken("a written State reads back");
        }
        if (tp3::stateToJson(again) != written) broken("the round trip is exact");
    }
    return 0;
}
