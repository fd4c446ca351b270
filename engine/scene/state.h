// Everything a frame depends on, as plain data: no Vulkan, no GLFW.
// The four uniform blocks keep the course's names and field names.
#pragma once
#include <glm/glm.hpp>

namespace tp3 {

enum Illumination : int { Lambert = 0, Gouraud = 1, Phong = 2 };
enum TextureChoice : int { TextureNone = 0, TextureDice = 1, TextureCheckerboard = 2 };
enum BlackTexel : int { BlackTexelBlack = 0, BlackTexelHalf = 1, BlackTexelTransparent = 2 };
// The accuracy lens (render/lens.h): the frame as drawn, the exact surface, the error map.
enum LensView : int { LensFrame = 0, LensExact = 1, LensError = 2 };
enum Model : int { Cube = 0, Torus, Sphere, Teapot, SecondCube, Cylinder, Cone, ModelCount };

// LightSource[0] (light position in world coordinates; the frame packing moves it to eye space)
struct LightSourceParameters {
    glm::vec4 ambient{1, 1, 1, 1};
    glm::vec4 diffuse{1, 1, 1, 1};
    glm::vec4 specular{1, 1, 1, 1};
    glm::vec4 position{4, 1, 15, 1};
    glm::vec3 spotDirection{-5, -2, -10};
    float spotExponent = 1.0f;
    float spotCutoff = 15.0f;  // degrees, [0, 90] or 180
    float constantAttenuation = 1.0f;
    float linearAttenuation = 0.0f;
    float quadraticAttenuation = 0.0f;
};

struct MaterialParameters {
    glm::vec4 emission{0, 0, 0, 1};
    glm::vec4 ambient{0.1f, 0.1f, 0.1f, 1};
    glm::vec4 diffuse{1.0f, 0.1f, 1.0f, 1};
    glm::vec4 specular{1, 1, 1, 1};
    float shininess = 100.0f;
};

struct LightModelParameters {
    glm::vec4 ambient{0, 0, 0, 1};
    bool localViewer = false;
    bool twoSide = false;
};

struct VarsUnif {
    int typeIllumination = Phong;
    bool utiliseBlinn = false;
    bool utiliseDirect = false;
    bool afficheNormales = false;
    int texnumero = TextureNone;
    bool utiliseCouleur = true;
    int afficheTexelNoir = BlackTexelBlack;
};

struct State {
    LightSourceParameters LightSource;
    MaterialParameters FrontMaterial;
    LightModelParameters LightModel;
    VarsUnif varsUnif;

    int model = Cube;
    // Lambert's face normal: from a geometry shader (false, as the statement asks) or from the
    // screen derivatives of the position in the fragment shader (devices without geometry
    // shaders; the report's question 1).
    bool lambertByDerivatives = false;
    int tessellation = 0;  // 0: each model's own default; otherwise segments per direction

    // model rotation (degrees): theta wraps to [0,360), phi is clamped to [-90,90]
    float theta = 0.0f;
    float phi = 0.0f;
    float modelScale = 5.0f;
    float cameraDistance = 30.0f;

    bool perspective = false;
    float orthoHalfHeight = 8.0f;
    float fovy = 35.0f;  // degrees
    float nearPlane = 0.1f;
    float farPlane = 60.0f;

    int width = 900;
    int height = 600;
    glm::vec4 background{0.4f, 0.2f, 0.0f, 1.0f};

    bool showAxes = true;
    float axesLength = 8.0f;
    bool showLightMarker = true;
    bool wireframe = false;
    // Anisotropic texture filtering where the device offers it. lavapipe's anisotropic filter
    // is not bilinear even when magnifying, so the oracle comparisons turn it off.
    bool anisotropicFiltering = true;

    // SPACE animation
    bool animate = false;
    float animPhiStep = 0.5f;    // sign flips when phi bounces at +-90
    float animSpotStep = 0.3f;   // sign flips when the cutoff reaches 5 or 60 degrees
    int frame = 0;               // frames rendered so far

    // Key k: the texture slides over the surface (the report's question 2), by textureScroll
    // texture units per second of a nominal 60 Hz frame clock.
    bool textureSliding = false;
    glm::vec2 textureScroll{0.25f, 0.125f};

    // What the window shows (key l): LensView. Not the course's: the error of the frame against
    // the models' true shapes.
    int lens = LensFrame;
};

}  // namespace tp3
