// tp3-make-textures: draws the die atlas and the checkerboard (tools/texture_art.cpp)
// and writes them as textures/de.png and textures/echiquier.png. The committed files are this
// tool's output; running it again rewrites them byte for byte. The build never runs it.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include "cli_args.h"
#include "io/image_io.h"
#include "texture_art.h"

namespace {

void write(const std::string& path, const tp3::ImageRGBA8& image) {
    tp3::writePng(path, image.width, image.height, image.rgba);
    std::printf("wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = TP3_SOURCE_DIR "/textures";
    tp3cli::OptionReader cli("tp3-make-textures",
                             "Draws the TP3 textures and writes them as RGBA8 PNGs:\n"
                             "  DIR/de.png         512x512 die atlas (3x3 cells: [ ][4][ ] / [2][1][5] / [ ][3][6])\n"
                             "  DIR/echiquier.png  256x256 checkerboard, 8x8 squares, top-left square black",
                             "Exit status: 0 done, 1 writing failed, 2 bad usage.\n");
    cli.text("--out", out, "DIR", "where to write them (default " TP3_SOURCE_DIR "/textures)");
    return tp3cli::runReportingErrors("tp3-make-textures", cli.usage(), [&] {
        if (!cli.parse(argc, argv)) return 0;
        std::filesystem::create_directories(out);
        write(out + "/de.png", tp3::makeDiceAtlas());
        write(out + "/echiquier.png", tp3::makeCheckerboard());
        return 0;
    });
}
