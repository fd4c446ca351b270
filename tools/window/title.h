// The window title: the state a user is looking at, and the frame rate.
#pragma once
#include <optional>
#include <string>
#include "render/lens.h"
#include "scene/state.h"

namespace tp3w {

// lens: the accuracy lens's numbers, shown while the lens is on.
std::string windowTitle(const tp3::State& s, double framesPerSecond,
                        const std::optional<tp3::LensStats>& lens = std::nullopt);
// The lens's console line (and the title's tail): "lens exact surface: RMSE 2.28, max 17 (1/255)
// over 123456 covered pixels; frame 1.62 ms, exact 3.10 ms".
std::string lensLine(const tp3::State& s, const tp3::LensStats& lens);

}  // namespace tp3w
