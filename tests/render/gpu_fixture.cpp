#include "gpu_fixture.h"
#include <cstdlib>
#include <memory>

namespace tp3::test {
namespace {

// Validation is always on in render tests, whatever the environment says.
ContextOptions testOptions() {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    return o;
}

struct Shared {
    Headless h8, h32, uber;
    bool made8 = false, made32 = false, madeUber = false;
    int seenWarnings = 0, seenErrors = 0;
    ~Shared() {
        if (made8) destroyHeadless(h8);
        if (made32) destroyHeadless(h32);
        if (madeUber) destroyHeadless(uber);
    }
};

Shared& shared() {
    static Shared s;
    return s;
}

// Leaks are reported at device destruction, after the last test: check them there.
class LeakCheck : public ::testing::Environment {
public:
    void TearDown() override {
        Shared& s = shared();
        std::shared_ptr<ValidationLog> logs[3] = {s.h8.ctx.log, s.h32.ctx.log, s.uber.ctx.log};
        if (s.made8) destroyHeadless(s.h8);
        if (s.made32) destroyHeadless(s.h32);
        if (s.madeUber) destroyHeadless(s.uber);
        s.made8 = s.made32 = s.madeUber = false;
        for (auto& log : logs)
            if (log) {
                EXPECT_EQ(log->errors.load(), 0) << "validation errors (see stderr), e.g. leaks";
                EXPECT_EQ(log->warnings.load(), 0) << "validation warnings (see stderr)";
            }
    }
};
const auto* kLeakCheck = ::testing::AddGlobalTestEnvironment(new LeakCheck);

int total(const Headless& h, bool errors) {
    if (!h.ctx.log) return 0;
    return errors ? h.ctx.log->errors.load() : h.ctx.log->warnings.load();
}

}  // namespace

Headless& gpu8() {
    Shared& s = shared();
    if (!s.made8) {
        createHeadless(s.h8, testOptions(), VK_FORMAT_R8G8B8A8_UNORM);
        s.made8 = true;
    }
    return s.h8;
}

Headless& gpu32f() {
    Shared& s = shared();
    if (!s.made32) {
        createHeadless(s.h32, testOptions(), VK_FORMAT_R32G32B32A32_SFLOAT);
        s.made32 = true;
    }
    return s.h32;
}

Headless& gpu8Uber() {
    Shared& s = shared();
    if (!s.madeUber) {
        RendererOptions o;
        o.shading = Shading::Uber;
        createHeadless(s.uber, testOptions(), VK_FORMAT_R8G8B8A8_UNORM, o);
        s.madeUber = true;
    }
    return s.uber;
}

void expectNoValidationMessages() {
    Shared& s = shared();
    const int w = total(s.h8, false) + total(s.h32, false) + total(s.uber, false);
    const int e = total(s.h8, true) + total(s.h32, true) + total(s.uber, true);
    EXPECT_EQ(e, s.seenErrors) << "the validation layer reported errors (see stderr)";
    EXPECT_EQ(w, s.seenWarnings) << "the validation layer reported warnings (see stderr)";
    s.seenErrors = e;
    s.seenWarnings = w;
}

}  // namespace tp3::test
