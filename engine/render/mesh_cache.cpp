#include "render/mesh_cache.h"
#include <algorithm>

namespace tp3 {
namespace {

void retire(std::map<MeshKey, GpuMesh>& meshes, MeshUse& use, std::map<MeshKey, uint64_t>::iterator it,
            uint32_t framesInFlight) {
    auto mesh = meshes.find(it->first);
    if (mesh != meshes.end()) {
        use.retired.push_back({mesh->second, it->second + framesInFlight + 1});
        meshes.erase(mesh);
        ++use.released;
    }
    use.lastDrawn.erase(it);
}

}  // namespace

void destroyMesh(Context& ctx, GpuMesh& m) {
    destroyBuffer(ctx, m.vertices);
    destroyBuffer(ctx, m.indices);
    destroyBuffer(ctx, m.corners);
    m.count = m.cornerCount = 0;
}

void useMesh(Context& ctx, std::map<MeshKey, GpuMesh>& meshes, MeshUse& use, const MeshKey& key, uint64_t frame,
             uint32_t framesInFlight, bool keep, bool made) {
    use.latest = key;
    if (keep) {
        use.kept.insert(key);
        use.lastDrawn.erase(key);
    } else if (!use.kept.count(key) && (made || use.lastDrawn.count(key))) {
        use.lastDrawn[key] = frame;
    }
    std::erase_if(use.retired, [&](MeshUse::Retired& r) {
        if (r.destroyAt > frame) return false;
        destroyMesh(ctx, r.mesh);
        return true;
    });
    // Compared as lastDrawn + idle < frame: the counter starts again at 0 after a shader reload
    // (the device idle then), and an older, larger lastDrawn must not wrap round.
    for (auto it = use.lastDrawn.begin(); it != use.lastDrawn.end();) {
        auto next = std::next(it);
        if (it->first != key && it->second + kMeshIdleFrames < frame) retire(meshes, use, it, framesInFlight);
        it = next;
    }
    while (use.lastDrawn.size() > kMaxOtherMeshes + (use.lastDrawn.count(key) ? 1 : 0)) {
        auto oldest = use.lastDrawn.end();
        for (auto it = use.lastDrawn.begin(); it != use.lastDrawn.end(); ++it)
            if (it->first != key && (oldest == use.lastDrawn.end() || it->second < oldest->second)) oldest = it;
        retire(meshes, use, oldest, framesInFlight);
    }
}

int retireAllButTheLatest(std::map<MeshKey, GpuMesh>& meshes, MeshUse& use, uint64_t frame,
                          uint32_t framesInFlight) {
    int retired = 0;
    for (auto it = use.lastDrawn.begin(); it != use.lastDrawn.end();) {
        auto next = std::next(it);
        if (it->first != use.latest) {
            retire(meshes, use, it, framesInFlight);
            ++retired;
        }
        it = next;
    }
    for (auto& [key, m] : meshes) {
        if (!m.corners.buffer || key == use.latestCorners) continue;
        GpuMesh corners;
        std::swap(corners.corners, m.corners);
        m.cornerCount = 0;
        use.retired.push_back({corners, frame + framesInFlight + 1});
        ++retired;
    }
    return retired;
}

size_t meshesAlive(const std::map<MeshKey, GpuMesh>& meshes, const MeshUse& use) {
    return meshes.size() + use.retired.size();
}

void destroyRetiredMeshes(Context& ctx, MeshUse& use) {
    for (MeshUse::Retired& r : use.retired) destroyMesh(ctx, r.mesh);
    use.retired.clear();
}

}  // namespace tp3
