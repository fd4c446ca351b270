#include "render/anticipation.h"
#include <algorithm>
#include "controls/controls.h"
#include "io/texture_io.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "render/scene_resources.h"

namespace tp3 {
namespace {

bool contains(const std::vector<PipelineKey>& keys, const PipelineKey& k) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
}

// Whether the texture s shows can be drawn: loaded now if it was never tried. A file that
// cannot be used is remembered (Renderer::refusedTextures), so it is not read again each idle
// step; the key that asks for it says why, as before.
bool textureUsable(Renderer& r, const State& s) {
    const int t = s.varsUnif.texnumero;
    if (t == TextureNone || r.textures.count(t)) return true;
    if (r.refusedTextures.count(t)) return false;
    try {
        prepareTexture(r, t);
        return true;
    } catch (const TextureError&) {
        return false;
    }
}

}  // namespace

std::vector<Neighbour> neighbourStates(const Renderer& r, const State& current, size_t room) {
    std::vector<PipelineKey> seen = variantKeysOf(r, current);
    std::vector<Neighbour> states;
    size_t taken = 0;
    for (const KeyEntry& e : controlsTable()) {
        if (!e.available || e.action != KeyAction::None) continue;
        State next;
        try {
            next = applyInput(current, e.tokens.front()).state;
        } catch (const InputError&) {
            continue;  // a key refused in this state
        }
        // A texture that cannot be used: the key refuses, nothing to anticipate (as at start-up).
        if (r.refusedTextures.count(next.varsUnif.texnumero)) continue;
        std::vector<PipelineKey> keys = variantKeysOf(r, next), fresh;
        for (const PipelineKey& k : keys)
            if (!contains(seen, k)) fresh.push_back(k);
        if (fresh.empty()) continue;
        if (taken + fresh.size() > room) break;
        taken += fresh.size();
        seen.insert(seen.end(), fresh.begin(), fresh.end());
        states.push_back({next, std::move(keys)});
    }
    return states;
}

bool anticipateStep(Renderer& r, const State& current, double secondsLeft, bool still) {
    ModelPipelines& m = r.modelPipelines;
    if (m.settings.shading != Shading::Hybrid || !m.settings.warmFirst || !warmDrawsOn(r)) return false;
    collectBuilt(m);
    const std::vector<PipelineKey> own = variantKeysOf(r, current);
    const size_t room = m.settings.maxVariants == 0
                            ? SIZE_MAX
                            : m.settings.maxVariants - std::min(m.settings.maxVariants, own.size());
    const std::vector<Neighbour> neighbours = neighbourStates(r, current, room);
    m.pinned = {own.begin(), own.end()};
    for (const Neighbour& n : neighbours) m.pinned.insert(n.keys.begin(), n.keys.end());
    // What was made for the states one key away from an earlier state and never drawn.
    dropStaleAnticipated(*r.ctx, m);
    if (!m.building.empty()) return false;  // one at a time, and none beside a frame's own
    // The first neighbour whose variants are all made and whose first draw fits.
    const Neighbour* toDraw = nullptr;
    std::vector<PipelineKey> toFirstDraw;
    for (const Neighbour& n : neighbours) {
        auto anyIn = [&n](const auto& set) {
            return std::any_of(n.keys.begin(), n.keys.end(), [&](const PipelineKey& k) { return set.count(k) > 0; });
        };
        if (anyIn(m.failed)) continue;  // über draws it: nothing to anticipate
        if (!textureUsable(r, n.state)) return true;  // tried now: the next step passes over it
        bool started = false;
        for (const PipelineKey& k : n.keys) started = startVariantBuild(*r.ctx, m, k, &n.state, true) || started;
        if (started) return true;
        if (toDraw || !anyIn(m.created)) continue;
        std::vector<PipelineKey> made;
        for (const PipelineKey& k : n.keys)
            if (m.created.count(k)) made.push_back(k);
        // Where the next frame would wait for it, a later neighbour's may still fit (one
        // drawn before on this machine, where this one was not).
        if (still || firstDrawSeconds(r, made) < secondsLeft) {
            toDraw = &n;
            toFirstDraw = std::move(made);
        }
    }
    if (!toDraw) return false;
    for (const PipelineKey& k : toFirstDraw) takeCreated(m, k);
    warmFrame(r, toDraw->state, toFirstDraw);
    return true;
}

}  // namespace tp3
