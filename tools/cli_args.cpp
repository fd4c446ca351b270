#include "cli_args.h"
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string_view>
#include "controls/controls.h"
#include "io/state_json.h"
#include "io/texture_io.h"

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

template <class T>
T parseWhole(const std::string& v, const std::string& option, T min, T max, const char* what) {
    T n{};
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc{} || end != v.data() + v.size() || n < min || n > max)
        throw UsageError(option + ": expected " + what + " in " + std::to_string(min) + ".." + std::to_string(max) +
                         ", got '" + v + "'");
    return n;
}

// --help asked for: thrown by its flag as it is parsed, so the options after it are not read
// (as before: --help is answered wherever it comes, unless an earlier option was wrong).
struct HelpRequested {};

// The help in this project's layout: the usage line first, then the description, then each
// section's options with their value's name (no CLI11 type names or defaults).
class Formatter : public CLI::Formatter {
public:
    explicit Formatter(std::function<std::string()> usage) : usage_(std::move(usage)) { column_width(24); }
    std::string make_usage(const CLI::App*, std::string) const override { return usage_(); }
    std::string make_description(const CLI::App* app) const override { return "\n" + app->get_description() + "\n"; }
    std::string make_option_opts(const CLI::Option* opt) const override {
        return opt->get_items_expected_max() == 0 ? "" : " " + opt->get_type_name();
    }
    // Each section: a blank line, its title, its options (CLI11's puts two blank lines between).
    std::string sections(const CLI::App* app) const {
        std::string out;
        for (const std::string& group : app->get_groups()) {
            const auto opts = app->get_options(
                [&](const CLI::Option* opt) { return opt->get_group() == group && opt->nonpositional(); });
            if (group.empty() || opts.empty()) continue;
            out += "\n" + group + ":\n";
            for (const CLI::Option* opt : opts) out += make_option(opt, false);
        }
        return out;
    }
    std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode) const override {
        std::string footer = app->get_footer();
        return make_usage(app, name) + make_description(app) + sections(app) +
               (footer.empty() ? "" : "\n" + footer);
    }

private:
    std::function<std::string()> usage_;
};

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
    return int(parseWhole<long long>(v, option, min, max, "a count"));
}

long long parseInteger(const std::string& v, const std::string& option, long long min, long long max) {
    return parseWhole(v, option, min, max, "an integer");
}

unsigned long long parseInteger(const std::string& v, const std::string& option, unsigned long long min,
                                unsigned long long max) {
    return parseWhole(v, option, min, max, "an integer");
}

std::vector<std::pair<std::string, tp3::Shading>> shadingChoices() {
    std::vector<std::pair<std::string, tp3::Shading>> choices;
    for (tp3::Shading s : {tp3::Shading::Uber, tp3::Shading::Specialized, tp3::Shading::Hybrid})
        choices.emplace_back(tp3::shadingName(s), s);
    return choices;
}

std::vector<std::pair<std::string, std::optional<bool>>> lambertChoices() {
    return {{"geometry", false}, {"derivatives", true}};
}

const char* const kLambertHelp =
    "Lambert's face normal: geometry (default, from a geometry shader,\n"
    "as the statement asks) or derivatives (dFdx/dFdy in the fragment\n"
    "shader, no geometry stage); overrides the state file. A device\n"
    "without geometry shaders always uses derivatives";

std::vector<std::pair<std::string, tp3::WireframeStyle>> wireframeChoices() {
    return {{"auto", tp3::WireframeStyle::Auto},
            {"lines", tp3::WireframeStyle::PolygonLines},
            {"filled", tp3::WireframeStyle::FilledEdges},
            {"geometry", tp3::WireframeStyle::GeometryLines}};
}

const char* const kWireframeHelp =
    "how key g draws: auto (default: on llvmpipe, whose polygon-mode\n"
    "lines are slow, filled for models of many triangles such as the\n"
    "teapot, lines for the others; lines elsewhere), lines (polygon\n"
    "mode LINE, as the course), filled (triangles whose fragments\n"
    "off the edges are discarded), geometry (each triangle's edges\n"
    "as lines from a geometry stage)";

OptionReader::OptionReader(std::string program, std::string description, std::string footer)
    : app_(std::make_unique<CLI::App>(description, program)), program_(std::move(program)) {
    app_->set_help_flag();  // ours below: answered in order, and in this project's layout
    // Unknown arguments are collected, then reported by name (parse), not as CLI11's "The
    // following argument was not expected".
    app_->allow_extras();
    app_->footer(footer);
    app_->formatter(std::make_shared<Formatter>([this] { return usage(); }));
    app_->add_flag_callback("-h,--help", [] { throw HelpRequested{}; }, "this text")
        ->disable_flag_override()
        ->trigger_on_parse();
    usageTokens_.push_back("[--help]");
}

OptionReader::~OptionReader() = default;

void OptionReader::section(const std::string& title, bool inUsage) {
    group_ = title;
    inUsage_ = inUsage;
}

void OptionReader::hidden() {
    group_ = "";
    inUsage_ = false;
}

void OptionReader::flag(const std::string& name, bool& target, const std::string& help, bool value) {
    app_->add_flag_callback(name, [&target, value] { target = value; }, help)
        ->group(group_)
        ->disable_flag_override()
        ->trigger_on_parse();
    if (inUsage_) usageTokens_.insert(usageTokens_.end() - 1, "[" + name + "]");
}

void OptionReader::value(const std::string& name, const std::string& metavar, const std::string& help,
                         std::function<void(const std::string&)> apply) {
    app_->add_option(
            name,
            [apply = std::move(apply)](const CLI::results_t& results) {
                for (const std::string& r : results) apply(r);
                return true;
            },
            help)
        ->type_name(metavar)
        ->expected(1)
        ->group(group_)
        ->trigger_on_parse();
    if (inUsage_) usageTokens_.insert(usageTokens_.end() - 1, "[" + name + " " + metavar + "]");
}

void OptionReader::text(const std::string& name, std::string& target, const std::string& metavar,
                        const std::string& help) {
    value(name, metavar, help, [&target](const std::string& v) { target = v; });
}

void OptionReader::count(const std::string& name, int& target, long min, long max, const std::string& help,
                         const std::string& metavar) {
    value(name, metavar, help, [&target, name, min, max](const std::string& v) { target = parseCount(v, name, min, max); });
}

void OptionReader::size(const std::string& name, std::optional<std::pair<int, int>>& target,
                        const std::string& help) {
    value(name, "WxH", help, [&target, name](const std::string& v) { target = parseSize(v, name); });
}

void OptionReader::choiceValue(const std::string& name, const std::vector<std::string>& names,
                               const std::string& help, std::function<void(size_t)> apply) {
    std::string metavar, list;
    for (size_t i = 0; i < names.size(); ++i) {
        metavar += (i ? "|" : "") + names[i];
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    }
    value(name, metavar, help, [names, name, list, apply = std::move(apply)](const std::string& v) {
        for (size_t i = 0; i < names.size(); ++i)
            if (v == names[i]) return apply(i);
        throw UsageError(name + ": expected " + list + ", got '" + v + "'");
    });
}

bool OptionReader::parse(int argc, char** argv) {
    try {
        app_->parse(argc, argv);
    } catch (const HelpRequested&) {
        std::printf("%s", help().c_str());
        return false;
    } catch (const CLI::ArgumentMismatch& e) {
        // An option's value is taken whatever it looks like, so the only one that can be
        // missing is the last argument's; otherwise a flag was given a value (--validate=1).
        const std::string last = argv[argc - 1], option = last.substr(0, last.find('='));
        const CLI::Option* opt = app_->get_option_no_throw(option);
        if (opt && opt->get_items_expected_max() > 0) throw UsageError(option + " needs a value");
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i], name = arg.substr(0, arg.find('='));
            const CLI::Option* flag = app_->get_option_no_throw(name);
            if (name != arg && flag && flag->get_items_expected_max() == 0)
                throw UsageError(name + " takes no value, got '" + arg + "'");
        }
        throw UsageError(e.what());
    } catch (const CLI::ParseError& e) {
        throw UsageError(e.what());
    }
    const std::vector<std::string> unknown = app_->remaining();
    if (!unknown.empty()) throw UsageError("unknown option '" + unknown.front() + "'");
    return true;
}

std::string OptionReader::usage() const {
    constexpr size_t kWidth = 96;
    const std::string lead = "usage: " + program_;
    std::string text = lead, line = lead;
    for (const std::string& token : usageTokens_) {
        if (line.size() + 1 + token.size() > kWidth && line.size() > lead.size()) {
            text += "\n" + std::string(lead.size(), ' ');
            line = std::string(lead.size(), ' ');
        }
        text += " " + token;
        line += " " + token;
    }
    return text + "\n";
}

std::string OptionReader::help() const { return app_->help(); }

int runReportingErrors(const char* program, const std::string& usage, const std::function<int()>& body) {
    try {
        return body();
    } catch (const std::exception& e) {
        const bool badInput = dynamic_cast<const UsageError*>(&e) || dynamic_cast<const tp3::InputError*>(&e) ||
                              dynamic_cast<const tp3::StateError*>(&e) ||
                              dynamic_cast<const tp3::TextureError*>(&e);
        std::fprintf(stderr, "%s: %s\n%s", program, e.what(), badInput ? usage.c_str() : "");
        return badInput ? 2 : 1;
    }
}

}  // namespace tp3cli
