#include "bench/window/key_freezes.h"
#include <algorithm>

namespace tp3w {

double medianOf(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<KeyFreeze> keyFreezes(const std::vector<LoggedFrame>& frames) {
    std::vector<size_t> keys;
    for (size_t i = 1; i < frames.size(); ++i)
        if (!frames[i].inputs.empty() && frames[i].presentMs > frames[0].presentMs + kFirstKeyAfterMs)
            keys.push_back(i);
    std::vector<KeyFreeze> out;
    for (size_t j = 0; j < keys.size(); ++j) {
        const size_t i = keys[j];
        const double t = frames[i].presentMs;
        const double next = j + 1 < keys.size() ? frames[keys[j + 1]].presentMs : frames.back().presentMs;
        KeyFreeze k;
        k.key = frames[i].inputs;
        k.presentMs = t;
        for (size_t f = i; f < frames.size() && frames[f].presentMs <= t + kFreezeWindowMs; ++f)
            k.worstMs = std::max(k.worstMs, frames[f].presentMs - frames[f - 1].presentMs);
        std::vector<double> steady, before;
        for (size_t f = i + 1; f < frames.size(); ++f)
            if (frames[f].presentMs >= t + kSteadyFromMs && frames[f].presentMs < next)
                steady.push_back(frames[f].frameMs);
        for (size_t f = 0; f < i; ++f)
            if (frames[f].presentMs > frames[i - 1].presentMs - kSteadyFromMs) before.push_back(frames[f].frameMs);
        k.steadyMs = medianOf(steady);
        k.beforeMs = medianOf(before);
        k.froze = k.worstMs > kFreezeMs && k.worstMs > kFreezeFactor * k.steadyMs;
        out.push_back(k);
    }
    return out;
}

}  // namespace tp3w
