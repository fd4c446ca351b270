#include "render/model_pipelines.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include "gpu/pipelines.h"
#include "gpu/targets.h"
#include "render/idle_priority.h"

namespace tp3 {

std::string describe(const PipelineKey& k) {
    std::string d = k.constants == kUberSpecialization ? "uber" : "specialized";
    d += "[";
    for (size_t i = 0; i < k.constants.size(); ++i) d += (i ? "," : "") + std::to_string(k.constants[i]);
    d += "]";
    if (k.lambert) d += "+geometry";
    if (k.wireframe) d += std::string("+wireframe (") + wireframeStyleName(k.wireframeStyle) + ")";
    if (k.layer == ModelLayer::Opaque) d += "+opaque layer";
    if (k.layer == ModelLayer::Partial) d += "+partial layer";
    if (k.layer == ModelLayer::Merged) d += "+merged layers";
    if (k.layer == ModelLayer::Blended) d += "+blend";
    return d;
}

namespace {

VkPipeline build(Context& ctx, const PipelineSources& s, const PipelineKey& key) {
    PipelineDesc d;
    d.vertex = s.vertex;
    const bool edges = key.wireframe && key.wireframeStyle == WireframeStyle::FilledEdges;
    const bool lines = key.wireframe && key.wireframeStyle == WireframeStyle::GeometryLines;
    d.geometry = lines ? s.lineGeometry : key.lambert ? s.geometry : VK_NULL_HANDLE;
    d.fragment = key.layer == ModelLayer::Partial  ? s.partialFragment
                 : key.layer == ModelLayer::Merged ? s.mergedFragment
                                                   : s.fragment;
    d.polygonMode = key.wireframe && key.wireframeStyle == WireframeStyle::PolygonLines ? VK_POLYGON_MODE_LINE
                                                                                 : VK_POLYGON_MODE_FILL;
    d.dynamicCull = true;
    d.blend = key.layer == ModelLayer::Blended ? Blend::Straight : Blend::None;
    // Blended: back faces, then front faces over them; where a fold makes the two depths
    // bit-equal the front face must still land (the lists' opaque layer draws it first).
    if (key.layer == ModelLayer::Blended) d.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    // The partial layer tests against the opaque layer's depth and writes only its lists (the
    // merged layers write the opaque fragments: model_merged.frag).
    d.colourWrite = d.depthWrite = key.layer != ModelLayer::Partial;
    d.colourFormat = s.colourFormat;
    d.depthFormat = s.depthFormat;
    d.cache = s.cache;
    // Constant 14 (model.frag's SC_LAYER) is the pass, not a switch: über pipelines set it too;
    // so is 15 (SC_GEOMETRY_FACING): with the geometry stage, the facing comes from it; and 17
    // (SC_FILLED_WIREFRAME): the fragments off the edges discarded (16 is exact.frag's); and 18
    // (SC_LINE_FACE_NORMAL): model_lines.geom gives its lines Lambert's face normal.
    const int layer = key.layer == ModelLayer::Opaque ? 1 : key.layer == ModelLayer::Blended ? 2 : 0;
    if (key.constants != kUberSpecialization || layer != 0 || key.lambert || edges || lines) {
        d.specialization.assign(key.constants.begin(), key.constants.end());
        d.specialization.push_back(layer);
        d.specialization.push_back(key.lambert || lines ? 1 : 0);
        d.specialization.push_back(0);
        d.specialization.push_back(edges ? 1 : 0);
        d.specialization.push_back(lines && key.lambert ? 1 : 0);
    }
    return createGraphicsPipeline(ctx, s.layout, d);
}

bool isVariant(const PipelineKey& k) { return k.constants != kUberSpecialization; }

// The least recently drawn variant, passing over the pinned ones unless all are, and never one
// the latest frame asked for (end() when only those are left).
std::map<PipelineKey, uint64_t>::iterator leastRecentlyDrawn(ModelPipelines& m) {
    auto oldest = m.lastDrawn.end();
    for (bool anyPinned : {false, true}) {
        for (auto it = m.lastDrawn.begin(); it != m.lastDrawn.end(); ++it)
            if ((anyPinned || !m.pinned.count(it->first)) && !m.frameOwn.count(it->first) &&
                (oldest == m.lastDrawn.end() || it->second < oldest->second))
                oldest = it;
        if (oldest != m.lastDrawn.end()) break;
    }
    return oldest;
}

// Made-ahead variants waiting for their first draw count against the bound as the ready ones
// do: they hold as much of the driver's memory. Not those a frame asked for: they are due for
// their first draw and join the ready ones then; counting them would evict, for a batch of
// them (a quick run of keys), the ready ones their own states draw with (the other layer of a
// transparent frame), which their first draws would then ask for again, for ever.
// A drawn variant leaves ready, its pipeline destroyed once no frame in flight can use it: a
// frame prepared as late as frame F may be in flight until framesInFlight more have been
// prepared (each waits for its slot's previous frame after its preparation). Returns the next.
using DrawnIt = std::map<PipelineKey, uint64_t>::iterator;
DrawnIt retireDrawn(ModelPipelines& m, DrawnIt it) {
    auto ready = m.ready.find(it->first);
    m.retired.push_back({ready->second, it->second + m.settings.framesInFlight + 1});
    m.ready.erase(ready);
    m.speculative.erase(it->first);
    return m.lastDrawn.erase(it);
}

void evictBeyondBound(ModelPipelines& m) {
    if (m.settings.maxVariants == 0) return;
    size_t variants = m.lastDrawn.size();
    for (const auto& [key, c] : m.created) variants += m.speculative.count(key);
    while (variants > m.settings.maxVariants) {
        const auto oldest = leastRecentlyDrawn(m);
        if (oldest == m.lastDrawn.end()) return;  // only the frame's own are left: they stay
        retireDrawn(m, oldest);
        ++m.evictions;
        --variants;
    }
}

// Moves finished workers' pipelines into ready; with wait, waits for all of them. Each future
// leaves the map before its result is read, so a failure cannot leave an empty future behind.
void collect(ModelPipelines& m, bool wait) {
    for (auto it = m.building.begin(); it != m.building.end();) {
        if (!wait && it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        const PipelineKey key = it->first;
        std::future<VkPipeline> result = std::move(it->second);
        it = m.building.erase(it);
        auto asked = m.askedBy.find(key);
        State askedBy = asked != m.askedBy.end() ? asked->second : State{};
        const bool toWarm = m.settings.warmFirst && asked != m.askedBy.end();
        if (asked != m.askedBy.end()) m.askedBy.erase(asked);
        try {
            VkPipeline p = result.get();
            m.built.push_back(key);
            if (toWarm) {
                m.created[key] = {p, std::move(askedBy)};
                evictBeyondBound(m);
            } else {
                addReadyVariant(m, key, p);
            }
        } catch (const std::exception& e) {
            m.failed.insert(key);
            m.speculative.erase(key);
            m.waitingSince.erase(key);
            std::fprintf(stderr, "tp3: warning: building %s failed (%s); the uber pipeline draws it\n",
                         describe(key).c_str(), e.what());
        }
    }
}

}  // namespace

VkPipeline pipelineForKey(Context& ctx, ModelPipelines& m, const PipelineKey& key) {
    auto it = m.ready.find(key);
    if (it != m.ready.end()) return it->second;
    VkPipeline p = build(ctx, m.sources, key);
    m.ready[key] = p;
    m.built.push_back(key);
    ++m.mainThreadBuilds;
    return p;
}

VkPipeline pipelineFor(Context& ctx, ModelPipelines& m, const Effects& effects, PipelineKey pass,
                       const State* state, bool* fallback) {
    if (fallback) *fallback = false;
    pass.constants = kUberSpecialization;
    if (m.settings.shading == Shading::Uber || m.uberOnly) return pipelineForKey(ctx, m, pass);
    PipelineKey variant = pass;
    variant.constants = specializationOf(effects, m.settings.guards);
    if (m.settings.shading == Shading::Specialized) return pipelineForKey(ctx, m, variant);

    collect(m, false);
    if (auto it = m.ready.find(variant); it != m.ready.end()) {
        m.lastDrawn[variant] = m.frame;
        m.speculative.erase(variant);
        return it->second;
    }
    // Asked for now: its first draw is due whatever it costs, and its build must not wait for
    // idle time. A speculative build still running at idle priority may get no core while the
    // machine is busy: the same variant is built again at normal priority, the first left to
    // finish unwaited (its pipeline destroyed then).
    if (auto it = m.building.find(variant); it != m.building.end() && m.speculative.count(variant)) {
        ModelPipelines::Leftover superseded;
        superseded.workers.push_back(std::move(it->second));
        m.building.erase(it);
        m.leftovers.push_back(std::move(superseded));
    }
    m.speculative.erase(variant);
    startVariantBuild(ctx, m, variant, state, false);
    ++m.fallbackDraws;
    if (fallback) *fallback = true;
    return pipelineForKey(ctx, m, pass);
}

bool startVariantBuild(Context& ctx, ModelPipelines& m, const PipelineKey& variant, const State* askedBy,
                       bool speculative) {
    if (m.ready.count(variant) || m.building.count(variant) || m.failed.count(variant) || m.created.count(variant))
        return false;
    if (askedBy) m.askedBy[variant] = *askedBy;
    if (speculative) {
        m.speculative.insert(variant);
        ++m.anticipatedBuilds;
    }
    std::shared_ptr<IdleThread> idle = speculative ? std::make_shared<IdleThread>() : nullptr;
    if (idle) m.idleThreads.push_back(idle);
    // By value: the worker owns its copies (the renderer may replace its own meanwhile).
    m.building[variant] = std::async(std::launch::async, [&ctx, sources = m.sources, variant,
                                                          before = m.settings.beforeBuild, idle] {
        if (!idle) {
            if (before) before(variant);
            return build(ctx, sources, variant);
        }
        idle->enter();  // a thread of its own (launch::async)
        try {
            if (before) before(variant);
            VkPipeline p = build(ctx, sources, variant);
            idle->leave();
            return p;
        } catch (...) {
            idle->leave();
            throw;
        }
    });
    return true;
}

void finishBuilding(Context&, ModelPipelines& m) { collect(m, true); }

void collectBuilt(ModelPipelines& m) { collect(m, false); }

namespace {

// A leftover worker's pipeline, once made: nobody draws with it.
void discard(Context& ctx, std::future<VkPipeline>& worker) {
    try {
        vkDestroyPipeline(ctx.device, worker.get(), nullptr);
    } catch (const std::exception&) {
        // Its failure concerns a build nobody waits for any more.
    }
}

void destroyModules(Context& ctx, const std::vector<VkShaderModule>& modules) {
    for (VkShaderModule s : modules)
        if (s) vkDestroyShaderModule(ctx.device, s, nullptr);
}

// The leftovers that have finished (all of them with wait).
void reapLeftovers(Context& ctx, ModelPipelines& m, bool wait) {
    std::erase_if(m.leftovers, [&](ModelPipelines::Leftover& l) {
        std::erase_if(l.workers, [&](std::future<VkPipeline>& w) {
            if (!wait && w.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
            discard(ctx, w);
            return true;
        });
        if (!l.workers.empty()) return false;
        destroyModules(ctx, l.modules);
        return true;
    });
    std::erase_if(m.idleThreads, [](const std::shared_ptr<IdleThread>& t) { return !t->running(); });
}

}  // namespace

void beginFramePipelines(Context& ctx, ModelPipelines& m) {
    ++m.frame;
    std::erase_if(m.retired, [&](const ModelPipelines::Retired& r) {
        if (r.destroyAt > m.frame) return false;
        vkDestroyPipeline(ctx.device, r.pipeline, nullptr);
        return true;
    });
    reapLeftovers(ctx, m, false);
}

void noteFrameVariants(ModelPipelines& m, const std::vector<PipelineKey>& keys) {
    m.frameOwn = {keys.begin(), keys.end()};
    const auto now = std::chrono::steady_clock::now();
    for (const PipelineKey& k : keys)
        if (!m.ready.count(k) && !m.failed.count(k)) m.waitingSince.emplace(k, now);
}

int dropStaleAnticipated(Context& ctx, ModelPipelines& m) {
    int n = 0;
    for (auto it = m.created.begin(); it != m.created.end();) {
        if (!m.speculative.count(it->first) || m.pinned.count(it->first)) {
            ++it;
            continue;
        }
        vkDestroyPipeline(ctx.device, it->second.pipeline, nullptr);  // never drawn: in no frame
        m.speculative.erase(it->first);
        it = m.created.erase(it);
        ++n;
    }
    m.dropped += n;
    return n;
}

double longestWaitSeconds(const ModelPipelines& m) {
    if (m.waitingSince.empty()) return 0.0;
    auto oldest = m.waitingSince.begin()->second;
    for (const auto& [key, since] : m.waitingSince) oldest = std::min(oldest, since);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - oldest).count();
}

bool idleWorkRunning(const ModelPipelines& m) {
    return std::any_of(m.idleThreads.begin(), m.idleThreads.end(),
                       [](const std::shared_ptr<IdleThread>& t) { return t->running(); });
}

bool raiseIdleWork(ModelPipelines& m) {
    bool all = true;
    for (const std::shared_ptr<IdleThread>& t : m.idleThreads) all = t->raise() && all;
    return all;
}

void handOverWorkers(ModelPipelines& from, ModelPipelines& to) {
    ModelPipelines::Leftover l;
    for (auto& [key, worker] : from.building) l.workers.push_back(std::move(worker));
    from.building.clear();
    from.askedBy.clear();
    if (!l.workers.empty()) {  // they read from's modules: those go with them
        PipelineSources& s = from.sources;
        l.modules = {s.vertex, s.geometry, s.lineGeometry, s.fragment, s.partialFragment, s.mergedFragment};
        s.vertex = s.geometry = s.lineGeometry = s.fragment = s.partialFragment = s.mergedFragment = VK_NULL_HANDLE;
        to.leftovers.push_back(std::move(l));
    }
    for (ModelPipelines::Leftover& old : from.leftovers) to.leftovers.push_back(std::move(old));
    from.leftovers.clear();
    to.idleThreads.insert(to.idleThreads.end(), from.idleThreads.begin(), from.idleThreads.end());
    from.idleThreads.clear();
}

void addReadyVariant(ModelPipelines& m, const PipelineKey& key, VkPipeline p) {
    m.ready[key] = p;
    m.waitingSince.erase(key);
    if (!isVariant(key)) return;
    m.lastDrawn[key] = m.frame;  // new: not the first to go
    evictBeyondBound(m);
}

int retireVariantsButTheFrames(ModelPipelines& m) {
    int retired = 0;
    for (auto it = m.lastDrawn.begin(); it != m.lastDrawn.end();) {
        if (m.frameOwn.count(it->first)) {
            ++it;
            continue;
        }
        it = retireDrawn(m, it);
        ++retired;
    }
    for (auto it = m.created.begin(); it != m.created.end();) {  // made ahead, never drawn
        if (m.frameOwn.count(it->first)) {
            ++it;
            continue;
        }
        m.retired.push_back({it->second.pipeline, m.frame + 1});
        m.speculative.erase(it->first);
        it = m.created.erase(it);
        ++retired;
    }
    return retired;
}

// The key by value: callers pass the created entry's own key, which erase destroys.
State takeCreated(ModelPipelines& m, PipelineKey key) {
    auto it = m.created.find(key);
    ModelPipelines::Created c = std::move(it->second);
    m.created.erase(it);
    m.speculative.erase(key);
    addReadyVariant(m, key, c.pipeline);
    m.warmed.push_back(key);
    return std::move(c.askedBy);
}

size_t pipelinesAlive(const ModelPipelines& m) { return m.ready.size() + m.created.size(); }

std::string hybridSummary(const ModelPipelines& m) {
    size_t variants = 0;
    for (const PipelineKey& k : m.built) variants += isVariant(k);
    return "hybrid: " + std::to_string(variants) + " variants built (" + std::to_string(m.anticipatedBuilds) +
           " ahead of their key, " + std::to_string(m.dropped) + " of those dropped unused), " +
           std::to_string(m.warmed.size()) + " first drawn off-screen, " + std::to_string(m.fallbackDraws) +
           " of " + std::to_string(m.framePasses) + " frame passes drawn by uber meanwhile, " +
           std::to_string(m.evictions) + " evicted";
}

void destroyModelPipelines(Context& ctx, ModelPipelines& m) {
    collect(m, true);  // no worker may still use the modules or the cache below
    reapLeftovers(ctx, m, true);
    for (auto& [key, p] : m.ready) vkDestroyPipeline(ctx.device, p, nullptr);
    for (auto& [key, c] : m.created) vkDestroyPipeline(ctx.device, c.pipeline, nullptr);
    m.created.clear();
    for (const ModelPipelines::Retired& r : m.retired) vkDestroyPipeline(ctx.device, r.pipeline, nullptr);
    m.retired.clear();
    m.lastDrawn.clear();
    m.speculative.clear();
    m.pinned.clear();
    m.frameOwn.clear();
    m.waitingSince.clear();
    for (VkShaderModule s : {m.sources.vertex, m.sources.geometry, m.sources.lineGeometry, m.sources.fragment,
                             m.sources.partialFragment, m.sources.mergedFragment})
        if (s) vkDestroyShaderModule(ctx.device, s, nullptr);
    m.ready.clear();
    m.sources.vertex = m.sources.geometry = m.sources.lineGeometry = m.sources.fragment = m.sources.partialFragment =
        m.sources.mergedFragment = VK_NULL_HANDLE;
}

}  // namespace tp3
