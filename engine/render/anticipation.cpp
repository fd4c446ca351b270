#include "render/anticipation.h"
#include <algorithm>
#include "scene/controls.h"

namespace tp3 {
namespace {

bool contains(const std::vector<PipelineKey>& keys, const PipelineKey& k) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
}

}  // namespace

std::vector<State> neighbourStates(const Renderer& r, const State& current, size_t room) {
    std::vector<PipelineKey> seen = variantKeysOf(r, current);
    std::vector<State> states;
    size_t taken = 0;
    for (const KeyEntry& e : controlsTable()) {
        if (!e.available || e.action != KeyAction::None) continue;
        State next;
        try {
            next = applyInput(current, e.tokens.front()).state;
        } catch (const InputError&) {
            continue;  // a key refused in this state
        }
        std::vector<PipelineKey> fresh;
        for (const PipelineKey& k : variantKeysOf(r, next))
            if (!contains(seen, k)) fresh.push_back(k);
        if (fresh.empty()) continue;
        if (taken + fresh.size() > room) break;
        taken += fresh.size();
        seen.insert(seen.end(), fresh.begin(), fresh.end());
        states.push_back(next);
    }
    return states;
}

bool anticipateStep(Renderer& r, const State& current, double secondsLeft, bool still) {
    ModelPipelines& m = r.modelPipelines;
    if (m.shading != Shading::Hybrid || !m.warmFirst || !warmDrawsOn(r)) return false;
    collectBuilt(m);
    const std::vector<PipelineKey> own = variantKeysOf(r, current);
    const size_t room = m.maxVariants == 0 ? SIZE_MAX : m.maxVariants - std::min(m.maxVariants, own.size());
    const std::vector<State> neighbours = neighbourStates(r, current, room);
    m.pinned = {own.begin(), own.end()};
    for (const State& n : neighbours)
        for (const PipelineKey& k : variantKeysOf(r, n)) m.pinned.insert(k);
    if (!m.building.empty()) return false;  // one at a time, and none beside a frame's own
    const State* toDraw = nullptr;  // the first neighbour whose variants are all made
    for (const State& n : neighbours) {
        const std::vector<PipelineKey> keys = variantKeysOf(r, n);
        if (std::any_of(keys.begin(), keys.end(), [&](const PipelineKey& k) { return m.failed.count(k) > 0; }))
            continue;  // über draws it: nothing to anticipate
        bool started = false;
        for (const PipelineKey& k : keys) started = startVariantBuild(*r.ctx, m, k, &n, true) || started;
        if (started) return true;
        if (!toDraw && std::any_of(keys.begin(), keys.end(), [&](const PipelineKey& k) { return m.created.count(k) > 0; }))
            toDraw = &n;
    }
    if (!toDraw || (!still && r.warmDrawSeconds >= secondsLeft)) return false;  // the next frame would wait
    for (const PipelineKey& k : variantKeysOf(r, *toDraw)) {
        auto c = m.created.find(k);
        if (c == m.created.end()) continue;
        const VkPipeline p = c->second.pipeline;
        m.created.erase(c);
        m.speculative.erase(k);
        addReadyVariant(m, k, p);
        m.warmed.push_back(k);
    }
    warmFrame(r, *toDraw);
    return true;
    return false;
}

}  // namespace tp3
