#include "bench/window/bench_options.h"
#include <functional>
#include <utility>
#include "bench/window/models.h"
#include "cli_args.h"

namespace tp3w {
namespace {

// A choice that may be given more than once, each occurrence adding one (the names in the
// message as OptionReader::choice words them).
void repeatedChoice(tp3cli::OptionReader& cli, const std::string& name, const std::vector<std::string>& names,
                    const std::string& help, std::function<void(size_t)> add) {
    std::string metavar, list;
    for (size_t i = 0; i < names.size(); ++i) {
        metavar += (i ? "|" : "") + names[i];
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    }
    cli.value(name, metavar, help, [names, name, list, add = std::move(add)](const std::string& v) {
        for (size_t i = 0; i < names.size(); ++i)
            if (v == names[i]) return add(i);
        throw tp3cli::UsageError(name + ": expected " + list + ", got '" + v + "'");
    });
}

}  // namespace

void declareBenchOptions(tp3cli::OptionReader& cli, BenchOptions& b) {
    cli.flag("--bench", b.on,
             "time the window against the headless renderer on both present\n"
             "paths, four models, two sizes; then whether each key freezes the\n"
             "paced window; --bench-table states: every state the keys reach\n"
             "(an Xvfb of its own if there is no display)");
    cli.value("--bench-frames", "A,B",
              "with --bench: steady frame = (time of B frames - time of A) / (B - A),\n"
              "default 21,321; the state table: intervals of frames A to B, default 10,60",
              [&b](const std::string& v) {
                  const size_t comma = v.find(',');
                  if (comma == std::string::npos)
                      throw tp3cli::UsageError("--bench-frames: expected A,B with 1 <= A < B, got '" + v + "'");
                  const int first = tp3cli::parseCount(v.substr(0, comma), "--bench-frames", 1);
                  const int last = tp3cli::parseCount(v.substr(comma + 1), "--bench-frames", 1);
                  if (last <= first)
                      throw tp3cli::UsageError("--bench-frames: expected A,B with 1 <= A < B, got '" + v + "'");
                  b.first = first;
                  b.last = last;
                  b.framesGiven = true;
              });
    cli.count("--bench-repeat", b.repeats, 1, 100, "with --bench: medians of N runs, default 3");
    cli.value("--bench-size", "WxH", "with --bench, repeatable: default 900x600 and 1800x1200",
              [&b](const std::string& v) { b.sizes.push_back(tp3cli::parseSize(v, "--bench-size")); });
    repeatedChoice(cli, "--bench-table", {"steady", "keys", "states", "all"},
                   "with --bench, repeatable: the steady table, the key table (does a key\n"
                   "freeze the paced window?), the state table (every state the keys\n"
                   "reach, worst first), or all three (default: steady and keys)",
                   [&b](size_t i) {
                       if (!b.tablesGiven) b.steadyTable = b.keyTable = b.stateTable = false;
                       b.tablesGiven = true;
                       b.steadyTable |= i == 0 || i == 3;
                       b.keyTable |= i == 1 || i == 3;
                       b.stateTable |= i == 2 || i == 3;
                   });
    std::vector<std::string> models;
    for (const Model& m : kModels) models.push_back(m.name);
    repeatedChoice(cli, "--bench-model", models,
                   "with --bench, repeatable: only these models (default: cube, torus,\n"
                   "sphere and teapot in the steady table, cube and teapot in the key\n"
                   "table, all five in the state table)",
                   [&b, models](size_t i) { b.models.push_back(models[i]); });
    const auto shadings = tp3cli::shadingChoices();
    std::vector<std::string> shadingNames;
    for (const auto& c : shadings) shadingNames.push_back(c.first);
    repeatedChoice(cli, "--bench-shading", shadingNames,
                   "with --bench, repeatable: the key table's shadings (default all three;\n"
                   "the steady table's is specialized)",
                   [&b, shadings](size_t i) { b.shadings.push_back(shadings[i].second); });
    repeatedChoice(cli, "--bench-cache", {"cold", "warm"},
                   "with --bench, repeatable: the key table's runs with Mesa's shader\n"
                   "cache and tp3's pipeline cache empty (cold) or filled by the cold\n"
                   "run (warm; one is made first if needed); default both",
                   [&b](size_t i) { (i == 0 ? b.cold : b.warm) = true; });
}

void declareHiddenBenchOptions(tp3cli::OptionReader& cli, BenchOptions& b) {
    cli.text("--bench-inject", b.inject, "KEYS", "");
    cli.count("--bench-key-gap", b.keyGapMs, 50, 10000, "");
    cli.count("--bench-state-limit", b.stateLimit, 1, 100000, "");
}

}  // namespace tp3w
