// A device without geometry shaders (MoltenVK, many mobile GPUs; simulated on lavapipe by
// leaving the feature off): accepted, and Lambert takes its face normal from derivatives.
#include "compare.h"
#include "gpu_fixture.h"
#include "reference/oracle.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

class NoGeometryShader : public GpuTest, public ::testing::WithParamInterface<Shading> {};

TEST_P(NoGeometryShader, LambertByDerivativesMatchesTheOracle) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;  // any use of a geometry stage would be reported
    o.withoutGeometryShader = true;
    RendererOptions ro;
    ro.shading = GetParam();
    Headless h;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    EXPECT_FALSE(h.ctx.features.geometryShader);
    for (int model : {Sphere, Teapot}) {
        State s = comparisonState(model);
        s.theta = 25;
        s.phi = 15;
        s.varsUnif.typeIllumination = Lambert;  // as asked, by a geometry stage: not here
        s.LightSource.spotCutoff = 30;
        const Comparison c = compareToOracle(renderFrame(h, s), renderOracle(s, makeModelMesh(model, 0)));
        EXPECT_TRUE(oracleMatch(c, modelName(model)));
    }
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    for (const std::string& line : builtPipelines(h.renderer))
        EXPECT_EQ(line.find("+geometry"), std::string::npos) << line;
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(Shadings, NoGeometryShader,
                         ::testing::Values(Shading::Uber, Shading::Specialized, Shading::Hybrid),
                         [](const ::testing::TestParamInfo<Shading>& info) {
                             return std::string(shadingName(info.param));
                         });

}  // namespace
}  // namespace tp3::test
