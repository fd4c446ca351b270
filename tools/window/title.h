// The window title: the state a user is looking at, and the frame rate.
#pragma once
#include <string>
#include "scene/state.h"

namespace tp3w {

std::string windowTitle(const tp3::State& s, double framesPerSecond);

}  // namespace tp3w
