// The models' meshes on the GPU and how long they are kept. Keys 1 and 2 make a mesh per
// tessellation (the teapot at 256 segments is about 120 MB), so only warmUp's meshes (every
// model at the start tessellation) are kept for good; of the others, the few drawn last stay,
// and one not drawn for kMeshIdleFrames goes. A released mesh is destroyed only once no frame
// in flight can use it, as ModelPipelines does with evicted pipelines.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "scene/mesh_bounds.h"

namespace tp3 {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;     // empty for non-indexed overlays
    uint32_t count = 0;  // indices, or vertices when not indexed
    MeshBounds bounds;   // the models' (overlays: unused)
    // The triangles' corners one after another, for the filled wireframe (render/wireframe.h):
    // made by the first frame that draws it, kept and released with the mesh.
    Buffer corners;
    uint32_t cornerCount = 0;
};

void destroyMesh(Context& ctx, GpuMesh& m);

using MeshKey = std::tuple<int, int, int>;  // (model, tessellation, texnumero)

// The meshes besides warmUp's kept at most, and the frames an unused one waits to go.
constexpr size_t kMaxOtherMeshes = 3;
constexpr uint64_t kMeshIdleFrames = 120;

// What the renderer knows of its model meshes' use (meshes the renderer did not make, such
// as the tests' own, are not in it and are never released).
struct MeshUse {
    std::set<MeshKey> kept;                 // warmUp's
    std::map<MeshKey, uint64_t> lastDrawn;  // the others: the frame that last drew each
    struct Retired {
        GpuMesh mesh;
        uint64_t destroyAt = 0;  // the first frame that cannot find it in flight
    };
    std::vector<Retired> retired;
    int released = 0;  // meshes retired so far
    MeshKey latest{-1, -1, -1};         // the mesh the latest draw used
    MeshKey latestCorners{-1, -1, -1};  // the mesh whose corners the latest draw used (or none)
};

// key is drawn by frame (keep: one of warmUp's; made: modelMesh has just made it, else it is
// followed only if it made it before). Then: destroys the retired meshes no frame in
// flight can use, and retires from meshes the others not drawn for kMeshIdleFrames, and the
// least recently drawn ones past kMaxOtherMeshes (never key). A frame prepared at frame F may
// be in flight until framesInFlight more have been prepared.
void useMesh(Context& ctx, std::map<MeshKey, GpuMesh>& meshes, MeshUse& use, const MeshKey& key, uint64_t frame,
             uint32_t framesInFlight, bool keep, bool made);
// The soak's memory readings: the meshes besides warmUp's but the latest draw's are retired,
// and every mesh's corners but latestCorners' (a kept mesh keeps its corners once made), so
// that what exists does not depend on the keys before. Returns how many were retired.
int retireAllButTheLatest(std::map<MeshKey, GpuMesh>& meshes, MeshUse& use, uint64_t frame,
                          uint32_t framesInFlight);
// Meshes holding memory: in the map, or retired and waiting for their frames to finish.
size_t meshesAlive(const std::map<MeshKey, GpuMesh>& meshes, const MeshUse& use);
void destroyRetiredMeshes(Context& ctx, MeshUse& use);

}  // namespace tp3
