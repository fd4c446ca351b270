// Keys 1 and 2 make a mesh per tessellation: the renderer keeps warmUp's meshes and a few
// recently drawn others, releases the rest once no frame in flight can draw them, and draws
// the same frames as a renderer that never released anything.
#include <set>
#include "controls/controls.h"
#include "gpu_fixture.h"
#include "render/first_draws.h"

namespace tp3::test {
namespace {

Headless& createValidated(Headless& h) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    createHeadless(h, o);
    return h;
}

void expectSilent(Headless& h) {
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0) << "validation spoke";
}

State small(State s) {
    s.width = 64;
    s.height = 48;
    return s;
}

// Every tessellation of three models: 15 meshes beyond warmUp's if none were released.
std::vector<std::string> tessellationWalk() {
    std::vector<std::string> keys;
    for (int model = 0; model < 3; ++model) {
        for (const char* k : {"2", "2", "2", "1", "1", "1", "1", "1", "2", "2", "2", "2", "2"}) keys.push_back(k);
        keys.push_back("m");
    }
    return keys;
}

TEST(MeshCache, TessellationKeysKeepTheMeshCountBounded) {
    Headless h;
    createValidated(h);
    State s = small(withKeys(State{}, "m"));  // the torus
    warmUp(h.renderer, s);
    const std::map<MeshKey, GpuMesh> warm = h.renderer.meshes;
    size_t most = 0;
    for (const std::string& key : tessellationWalk()) {
        s = withKeys(s, key);
        renderFrame(h, s);
        most = std::max(most, meshesAlive(h.renderer.meshes, h.renderer.meshUse));
    }
    // Besides warmUp's: kMaxOtherMeshes and the frame's own, and those retired while a frame
    // in flight (one here) may still draw them.
    EXPECT_LE(most, warm.size() + kMaxOtherMeshes + 1 + 2) << "meshes kept for ever";
    EXPECT_GT(h.renderer.meshUse.released, 0);
    for (const auto& [key, mesh] : warm) {
        ASSERT_TRUE(h.renderer.meshes.count(key)) << "a mesh warmUp made was released";
        EXPECT_EQ(h.renderer.meshes.at(key).vertices.buffer, mesh.vertices.buffer) << "and made again";
    }
    // Frames of released tessellations, made again, against a renderer that never released one.
    Headless fresh;
    createValidated(fresh);
    for (const char* keys : {"", "1 1", "2 2 2 2", "m m m m m 1", "m 2 2 2"}) {
        const State t = withKeys(s, keys);
        const FrameRGBA8 a = renderFrame(h, t), b = renderFrame(fresh, t);
        EXPECT_TRUE(a.rgba == b.rgba) << "keys \"" << keys << "\" after the walk: another frame";
    }
    destroyHeadless(fresh);
    expectSilent(fresh);
    destroyHeadless(h);
    expectSilent(h);
}

// With six frames in flight, a mesh a frame prepared in the last six may draw is alive
// (in the map or retired), whatever was released since.
TEST(MeshCache, NoFrameInFlightLosesItsMesh) {
    Headless h;
    createValidated(h);
    Renderer r;
    constexpr uint32_t kInFlight = 6;  // more than the meshes the bound keeps
    createRenderer(r, h.ctx, VK_FORMAT_R8G8B8A8_UNORM, kInFlight);
    State s = small(withKeys(State{}, "m"));
    std::vector<VkBuffer> drawn;  // each frame's mesh
    for (const std::string& key : tessellationWalk()) {
        s = withKeys(s, key);
        drawn.push_back(prepareFrame(r, s).mesh->vertices.buffer);
        std::set<VkBuffer> alive;
        for (const auto& [k, m] : r.meshes) alive.insert(m.vertices.buffer);
        for (const MeshUse::Retired& m : r.meshUse.retired) alive.insert(m.mesh.vertices.buffer);
        for (size_t f = drawn.size() > kInFlight + 1 ? drawn.size() - kInFlight - 1 : 0; f < drawn.size(); ++f)
            EXPECT_TRUE(alive.count(drawn[f])) << "frame " << f << "'s mesh destroyed " << drawn.size() - 1 - f
                                               << " frames later";
    }
    EXPECT_GT(r.meshUse.released, 0);
    destroyRenderer(r);
    destroyHeadless(h);
    expectSilent(h);
}

}  // namespace
}  // namespace tp3::test
