// The command line of the five programs (tp3, tp3-dump, tp3-bench, tp3-make-figures,
// tp3-make-textures): one reader, on CLI11, in which each option is declared once, with its
// value's range or choices and its help; the usage line and the --help text come from the
// declarations. Misuse is a UsageError, whose message the bad-input tests pin.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include "render/effects.h"
#include "render/wireframe.h"

namespace CLI {
class App;
}

namespace tp3cli {

// A misuse of the command line: the program prints it with its usage line and exits 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "WxH", each side in 1..16384; option names the flag in the message.
std::pair<int, int> parseSize(const std::string& v, const std::string& option);
// A whole number in min..max: "OPTION: expected a count in MIN..MAX, got 'V'".
int parseCount(const std::string& v, const std::string& option, long min, long max = 1000000);
// The same for the full range of 64-bit integers: "OPTION: expected an integer in MIN..MAX, got 'V'".
long long parseInteger(const std::string& v, const std::string& option, long long min, long long max);
unsigned long long parseInteger(const std::string& v, const std::string& option, unsigned long long min,
                                unsigned long long max);
// --shading's choices: uber, specialized, hybrid (tp3::shadingName).
std::vector<std::pair<std::string, tp3::Shading>> shadingChoices();
// --lambert's choices: geometry (false) or derivatives (true), State::lambertByDerivatives;
// unset keeps the state file's (or the default, geometry).
std::vector<std::pair<std::string, std::optional<bool>>> lambertChoices();
extern const char* const kLambertHelp;
// --wireframe's choices: auto, lines, filled (render/wireframe.h).
std::vector<std::pair<std::string, tp3::WireframeStyle>> wireframeChoices();
extern const char* const kWireframeHelp;

class OptionReader {
public:
    // description: the --help text's first paragraph; footer: what --help prints after the
    // options (exit status, the key table...).
    OptionReader(std::string program, std::string description, std::string footer = "");
    ~OptionReader();
    OptionReader(const OptionReader&) = delete;
    OptionReader& operator=(const OptionReader&) = delete;

    // ---- declarations, one per option, in the order of the usage line and the help ----
    // `help` may have several lines; `metavar` names the value in the usage and the help.
    // Every option may be given more than once: each occurrence is applied in order (the last
    // value wins, --keys adds up).

    // Sets target to `value` (true by default).
    void flag(const std::string& name, bool& target, const std::string& help, bool value = true);
    void text(const std::string& name, std::string& target, const std::string& metavar, const std::string& help);
    // A count in min..max (parseCount).
    void count(const std::string& name, int& target, long min, long max, const std::string& help,
               const std::string& metavar = "N");
    // WxH (parseSize).
    void size(const std::string& name, std::optional<std::pair<int, int>>& target, const std::string& help);
    // One of `choices`: "NAME: expected a, b or c, got 'v'".
    template <class T>
    void choice(const std::string& name, T& target, std::vector<std::pair<std::string, T>> choices,
                const std::string& help);
    // Anything else: apply parses one occurrence's value (throwing UsageError) and stores it.
    void value(const std::string& name, const std::string& metavar, const std::string& help,
               std::function<void(const std::string&)> apply);

    // Where the declarations that follow go: their own section of the help, titled, and
    // (inUsage false) left out of the usage line, e.g. a program's test aids. hidden(): neither
    // in the usage nor in the help.
    void section(const std::string& title, bool inUsage);
    void hidden();

    // Applies argv's options in order. Returns false when --help (or -h) came first: the help
    // has been printed and the program should exit 0. Throws UsageError: "unknown option
    // 'ARG'", "OPTION needs a value", or the value's own message.
    bool parse(int argc, char** argv);

    std::string usage() const;  // "usage: PROGRAM [--a X] [--b] ...", wrapped, with a newline
    std::string help() const;   // the usage, the description, the options by section, the footer

private:
    void choiceValue(const std::string& name, const std::vector<std::string>& names, const std::string& help,
                     std::function<void(size_t)> apply);

    std::unique_ptr<CLI::App> app_;
    std::string program_;
    std::string group_ = "Options";
    std::vector<std::string> usageTokens_;
    bool inUsage_ = true;
};

template <class T>
void OptionReader::choice(const std::string& name, T& target, std::vector<std::pair<std::string, T>> choices,
                          const std::string& help) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    choiceValue(name, names, help, [&target, choices](size_t i) { target = choices[i].second; });
}

// Runs a program's main body. Bad input of any kind (UsageError, and the loaders' InputError,
// StateError and TextureError) prints "program: message" and the usage line and returns 2; any
// other exception prints "program: message" and returns 1; otherwise body's own exit status.
int runReportingErrors(const char* program, const std::string& usage, const std::function<int()>& body);

}  // namespace tp3cli
