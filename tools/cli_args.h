// Command-line pieces shared by tp3 and tp3-dump, so both read a value the same way.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include "render/effects.h"

namespace tp3cli {

// A misuse of the command line: the program prints it with its usage line and exits 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "WxH", each side in 1..16384; option names the flag in the message.
std::pair<int, int> parseSize(const std::string& v, const std::string& option);
// A whole number in min..1000000.
int parseCount(const std::string& v, const std::string& option, long min);
tp3::Shading parseShadingOption(const std::string& v);

}  // namespace tp3cli
