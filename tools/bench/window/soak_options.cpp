#include "bench/window/soak_options.h"
#include <limits>
#include "cli_args.h"

namespace tp3w {

void declareSoakOptions(tp3cli::OptionReader& cli, SoakOptions& o) {
    cli.value("--soak", "N",
              "N frames of seeded random input (every key but q and ESC, drags,\n"
              "wheel steps, window resizes), then exit; implies --report-memory",
              [&o](const std::string& v) {
                  o.frames = int(tp3cli::parseInteger(v, "--soak", 1LL, 1000000LL));
                  o.reportMemory = true;
              });
    cli.text("--soak-log", o.log, "FILE", "the soak writes each frame's number, time in ms and inputs to FILE");
    cli.value("--seed", "S", "the soak's random seed (default 1)", [&o](const std::string& v) {
        o.seed = tp3cli::parseInteger(v, "--seed", 0ULL, std::numeric_limits<unsigned long long>::max());
    });
    cli.flag("--report-memory", o.reportMemory, "print the resident memory after 500 and 1000 frames and after the last");
    cli.text("--soak-frames", o.framesDir, "DIR",
             "the soak writes frames 1000, 1250, ... and the last, as presented, to DIR/N.png\n"
             "and their states to DIR/N.json");
    cli.text("--soak-fix-textures", o.fixTextures, "DIR",
             "the soak points TP3_TEXTURE_DIR at DIR from frame 600 (usable files swapped in)");
}

void finishSoakOptions(const SoakOptions& options, int& frames) {
    if (options.frames > 0 && frames == 0) frames = options.frames;
}

}  // namespace tp3w
