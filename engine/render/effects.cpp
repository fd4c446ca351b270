#include "render/effects.h"
#include <stdexcept>

namespace tp3 {

const char* shadingName(Shading s) {
    switch (s) {
        case Shading::Uber: return "uber";
        case Shading::Specialized: return "specialized";
        case Shading::Hybrid: return "hybrid";
    }
    return "?";
}

Effects effectsOf(const State& s) {
    const VarsUnif& v = s.varsUnif;
    Effects e;
    e.normalsAsColour = v.afficheNormales;
    e.illumination = v.typeIllumination;
    if (!e.normalsAsColour) {  // showing normals lights nothing and fetches no texel
        e.blinn = v.utiliseBlinn;
        e.direct3D = v.utiliseDirect;
        e.textured = v.texnumero != TextureNone;
    }
    if (e.textured) {
        e.materialColour = v.utiliseCouleur;
        e.blackTexel = v.afficheTexelNoir;
    }
    return e;
}

SpecializationValues specializationOf(const Effects& e) {
    return {e.illumination, e.blinn, e.direct3D, e.normalsAsColour,
            e.textured,     e.materialColour, e.blackTexel};
}

std::string describe(const Effects& e) {
    static const char* illumination[] = {"Lambert", "Gouraud", "Phong"};
    static const char* black[] = {"black", "half", "transparent"};
    std::string d = illumination[e.illumination];
    if (e.normalsAsColour) return d + "+normals";
    d += e.blinn ? "+Blinn" : "+PhongSpec";
    d += e.direct3D ? "+D3D" : "+OpenGL";
    if (e.textured) d += std::string("+texture/") + black[e.blackTexel] + (e.materialColour ? "" : "/white");
    return d;
}

}  // namespace tp3
