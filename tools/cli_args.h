// Command-line pieces shared by tp3 and tp3-dump, so both read a value the same way.
#pragma once
#include <functional>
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
// A whole number in min..max.
int parseCount(const std::string& v, const std::string& option, long min, long max = 1000000);
tp3::Shading parseShadingOption(const std::string& v);

// Runs a program's main body. Bad input of any kind (UsageError, and the loaders' InputError,
// StateError and TextureError) prints "program: message" and the usage line and returns 2; any
// other exception prints "program: message" and returns 1; otherwise body's own exit status.
int runReportingErrors(const char* program, const char* usage, const std::function<int()>& body);

}  // namespace tp3cli
