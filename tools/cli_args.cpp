#include "cli_args.h"
#include <cstdio>
#include <cstdlib>
#include <charconv>
#include <limits>
#include <string_view>
#include "scene/controls.h"
#include "scene/state_json.h"
#include "scene/texture_io.h"

namespace tp3cli {

namespace {

// One side of WxH: digits only (no sign, no space). sscanf's %d wrapped 4294967297 to 1, so an
// absurd size passed for 1x1; a number too long for any side now reads as just too large.
bool parseSide(std::string_view t, long long& side) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string_view::npos) return false;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), side);
    if (ec == std::errc::result_out_of_range) side = std::numeric_limits<long long>::max();
    return true;
}

}  // namespace

std::pair<int, int> parseSize(const std::string& v, const std::string& option) {
    const std::size_t x = v.find_first_of("xX");
    long long w = 0, h = 0;
    if (x == std::string::npos || !parseSide(std::string_view(v).substr(0, x), w) ||
        !parseSide(std::string_view(v).substr(x + 1), h))
        throw UsageError(option + ": expected WxH, e.g. 900x600, got '" + v + "'");
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError(option + ": each side must be in 1..16384, got '" + v + "'");
    return {int(w), int(h)};
}

int parseCount(const std::string& v, const std::string& option, long min, long max) {
    long long n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc{} || end != v.data() + v.size() || n < min || n > max)
        throw UsageError(option + ": expected a count in " + std::to_string(min) + ".." +
                         std::to_string(max) + ", got '" + v + "'");
    return int(n);
}

tp3::Shading parseShadingOption(const std::string& v) {
    try {
        return tp3::parseShading(v);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

int runReportingErrors(const char* program, const char* usage, const std::function<int()>& body) {
    try {
        return body();
    } catch (const std::exception& e) {
        const bool badInput = dynamic_cast<const UsageError*>(&e) || dynamic_cast<const tp3::InputError*>(&e) ||
                              dynamic_cast<const tp3::StateError*>(&e) ||
                              dynamic_cast<const tp3::TextureError*>(&e);
        std::fprintf(stderr, "%s: %s\n%s", program, e.what(), badInput ? usage : "");
        return badInput ? 2 : 1;
    }
}

}  // namespace tp3cli
