// One lavapipe context with validation for the whole render test binary; any validation
// warning or error fails the test during which it was reported.
#pragma once
#include <gtest/gtest.h>
#include <cmath>
#include "render/headless.h"
#include "scene/state.h"

namespace tp3::test {

// Shared renderers, created on first use (RGBA8 for PNG-like frames, RGBA32F for exact values).
Headless& gpu8();      // specialized pipelines (the dump's default)
Headless& gpu32f();
Headless& gpu8Uber();  // the über shader of the statement's section 3.2

// Fails the current test if the validation layer spoke since the last call.
void expectNoValidationMessages();

struct Rgb {
    double r, g, b;
};
inline Rgb pixel(const FrameRGBA8& f, int x, int y) {
    const uint8_t* p = &f.rgba[(size_t(y) * f.width + x) * 4];
    return {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0};
}
inline bool near(Rgb a, Rgb b, double tol) {
    return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

// Every test that renders derives from this: it checks validation after the test body.
class GpuTest : public ::testing::Test {
protected:
    void TearDown() override { expectNoValidationMessages(); }
};

}  // namespace tp3::test
