// The states of tp3 --bench's state table (bench/window/state_table.h), as the keys reach them.
#pragma once
#include <string>
#include <vector>

namespace tp3w {

// One state of the table: its name and the keys that reach it from the default state.
struct BenchState {
    std::string name, keys;
};
// The sample (docs/performance.md says what it leaves out): each model of --bench-model (default
// all of kModels) x none, die, transparent die, checkerboard, transparent checkerboard x filled or
// wireframe x orthographic or perspective x Phong or Lambert. The default state comes first.
std::vector<BenchState> benchStates(const std::vector<std::string>& models);

}  // namespace tp3w
