// Test aid: reads a window's pixels back from the X server (GetImage) into a PNG, so a test can
// check what the window shows, not only what tp3 captured from its own memory. The window must
// be mapped and unobscured (Xvfb without a window manager: always). 24-bit TrueColor only, the
// one visual the tests' Xvfb has.
// usage: tp3_window_grab WINDOW-ID OUT.png
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <xcb/xcb.h>
#include "io/image_io.h"

namespace {

int fail(const std::string& why) {
    std::fprintf(stderr, "tp3_window_grab: %s\n", why.c_str());
    return 1;
}

const xcb_visualtype_t* findVisual(const xcb_setup_t* setup, xcb_visualid_t id) {
    for (auto s = xcb_setup_roots_iterator(setup); s.rem; xcb_screen_next(&s))
        for (auto d = xcb_screen_allowed_depths_iterator(s.data); d.rem; xcb_depth_next(&d))
            for (auto v = xcb_depth_visuals_iterator(d.data); v.rem; xcb_visualtype_next(&v))
                if (v.data->visual_id == id) return v.data;
    return nullptr;
}

// The byte of a 32-bit little-endian pixel that holds the channel of mask (0xff << 8k).
int byteOf(uint32_t mask) {
    for (int k = 0; k < 4; ++k)
        if (mask == 0xffu << (8 * k)) return k;
    return -1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: tp3_window_grab WINDOW-ID OUT.png\n");
        return 2;
    }
    const xcb_window_t window = xcb_window_t(std::strtoul(argv[1], nullptr, 0));
    xcb_connection_t* c = xcb_connect(nullptr, nullptr);
    if (xcb_connection_has_error(c)) return fail("cannot open the display");
    xcb_get_geometry_reply_t* g = xcb_get_geometry_reply(c, xcb_get_geometry(c, window), nullptr);
    xcb_get_window_attributes_reply_t* a =
        xcb_get_window_attributes_reply(c, xcb_get_window_attributes(c, window), nullptr);
    if (!g || !a) return fail("no window " + std::string(argv[1]));
    const xcb_visualtype_t* v = findVisual(xcb_get_setup(c), a->visual);
    const int r = v ? byteOf(v->red_mask) : -1, gr = v ? byteOf(v->green_mask) : -1,
              b = v ? byteOf(v->blue_mask) : -1;
    if (r < 0 || gr < 0 || b < 0 || xcb_get_setup(c)->image_byte_order != XCB_IMAGE_ORDER_LSB_FIRST)
        return fail("the window's visual is not 8-bit TrueColor in 32-bit little-endian pixels");
    const int width = g->width, height = g->height;
    xcb_generic_error_t* error = nullptr;
    xcb_get_image_reply_t* image = xcb_get_image_reply(
        c, xcb_get_image(c, XCB_IMAGE_FORMAT_Z_PIXMAP, window, 0, 0, uint16_t(width), uint16_t(height), ~0u),
        &error);
    if (!image) return fail("GetImage failed (X error " + std::to_string(error ? error->error_code : 0) + ")");
    const size_t pixels = size_t(width) * height;
    if (size_t(xcb_get_image_data_length(image)) != pixels * 4) return fail("GetImage gave no 32-bit pixels");
    const uint8_t* data = xcb_get_image_data(image);
    std::vector<uint8_t> rgba(pixels * 4);
    for (size_t i = 0; i < pixels; ++i) {
        rgba[4 * i] = data[4 * i + r];
        rgba[4 * i + 1] = data[4 * i + gr];
        rgba[4 * i + 2] = data[4 * i + b];
        rgba[4 * i + 3] = 255;
    }
    tp3::writePng(argv[2], width, height, rgba);
    std::printf("tp3_window_grab: %dx%d from window %s\n", width, height, argv[1]);
    std::free(image);
    std::free(a);
    std::free(g);
    xcb_disconnect(c);
    return 0;
}
