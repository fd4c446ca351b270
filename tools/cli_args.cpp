#include "cli_args.h"
#include <cstdio>
#include <cstdlib>

namespace tp3cli {

std::pair<int, int> parseSize(const std::string& v, const std::string& option) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
        throw UsageError(option + ": expected WxH, e.g. 900x600, got '" + v + "'");
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError(option + ": each side must be in 1..16384, got '" + v + "'");
    return {w, h};
}

int parseCount(const std::string& v, const std::string& option, long min) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < min || n > 1000000)
        throw UsageError(option + ": expected a count in " + std::to_string(min) +
                         "..1000000, got '" + v + "'");
    return int(n);
}

tp3::Shading parseShadingOption(const std::string& v) {
    try {
        return tp3::parseShading(v);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

}  // namespace tp3cli
