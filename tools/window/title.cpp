#include "window/title.h"
#include <cstdio>

namespace tp3w {
namespace {

// Names as the controls table's console lines use them.
const char* const kModels[tp3::ModelCount] = {"cube",        "torus",    "sphere", "teapot",
                                              "second cube", "cylinder", "cone"};
const char* const kIllumination[] = {"Lambert", "Gouraud", "Phong"};
const char* const kTextures[] = {"none", "dice", "checkerboard"};
const char* const kBlackTexels[] = {"black", "half-coloured", "transparent"};

// A state read from a file is validated, but the title must not index out of range regardless.
const char* pick(const char* const* names, int count, int i) {
    return i >= 0 && i < count ? names[i] : "?";
}

}  // namespace

std::string lensLine(const tp3::State& s, const tp3::LensStats& l) {
    const char* const views[] = {"frame", "exact surface", "error map"};
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "lens %s: RMSE %.2f, max %d (1/255) over %llu covered pixels; frame %.2f ms, exact %.2f ms",
                  pick(views, 3, s.lens), l.rmse, l.maxError, static_cast<unsigned long long>(l.pixels), l.frameMs,
                  l.exactMs);
    return buf;
}

std::string windowTitle(const tp3::State& s, double fps, const std::optional<tp3::LensStats>& lens) {
    const tp3::VarsUnif& v = s.varsUnif;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "tp3 - %s | %s | specular %s | spot %s | cutoff %g | exponent %g | "
                  "shininess %g | texture %s | black texels %s | %s | %.0f fps",
                  pick(kModels, tp3::ModelCount, s.model),
                  pick(kIllumination, 3, v.typeIllumination), v.utiliseBlinn ? "Blinn" : "Phong",
                  v.utiliseDirect ? "Direct3D" : "OpenGL", s.LightSource.spotCutoff,
                  s.LightSource.spotExponent, s.FrontMaterial.shininess,
                  pick(kTextures, 3, v.texnumero), pick(kBlackTexels, 3, v.afficheTexelNoir),
                  s.perspective ? "perspective" : "orthographic", fps);
    if (s.lens != tp3::LensFrame && lens) return std::string(buf) + " | " + lensLine(s, *lens);
    return buf;
}

}  // namespace tp3w
