#include "render/effects.h"
#include <stdexcept>
#include "render/frame_data.h"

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
    e.lambertDerivatives = e.illumination == Lambert && s.lambertByDerivatives;
    e.twoSide = s.LightModel.twoSide;  // a back face shows -N, lit or as a colour
    if (e.normalsAsColour) {  // showing normals lights nothing and fetches no texel
        e.spot = e.specular = false;
        return e;
    }
    const LightProducts p = lightProducts(s);
    e.spot = s.LightSource.spotCutoff < 180.0f;
    e.direct3D = e.spot && v.utiliseDirect;
    e.distanceAttenuation = p.attenuationVaries;
    e.specular = p.specular != glm::vec3(0.0f);
    e.blinn = e.specular && v.utiliseBlinn;
    e.localViewer = e.specular && s.LightModel.localViewer;  // only the highlight looks at O
    e.sceneColour = p.scene != glm::vec3(0.0f);
    e.textured = v.texnumero != TextureNone;
    if (e.textured) e.blackTexel = v.afficheTexelNoir;
    return e;
}

SpecializationValues specializationOf(const Effects& e, bool guards) {
    return {e.illumination, e.blinn,    e.direct3D,   e.normalsAsColour,
            e.textured,     e.blackTexel, e.spot,     e.distanceAttenuation,
            e.specular,     e.localViewer, e.twoSide, e.sceneColour,
            e.lambertDerivatives, guards ? -1 : 0};
}

std::string describe(const Effects& e) {
    static const char* illumination[] = {"Lambert", "Gouraud", "Phong"};
    static const char* black[] = {"black", "half", "transparent"};
    std::string d = illumination[e.illumination];
    if (e.lambertDerivatives) d += "(derivatives)";
    if (e.normalsAsColour) return d + "+normals";
    if (e.specular) d += e.blinn ? "+Blinn" : "+PhongSpec";
    else d += "+noSpecular";
    if (e.spot) d += e.direct3D ? "+D3D" : "+OpenGL";
    else d += "+pointLight";
    if (e.distanceAttenuation) d += "+attenuation";
    if (e.localViewer) d += "+localViewer";
    if (e.twoSide) d += "+twoSide";
    if (e.sceneColour) d += "+sceneColour";
    if (e.textured) d += std::string("+texture/") + black[e.blackTexel];
    return d;
}

}  // namespace tp3
