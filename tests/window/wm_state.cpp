// Test aid standing in for a window manager (Xvfb has none): minimises or restores a window the
// way a window manager does, by unmapping or mapping it and setting its WM_STATE property
// (ICCCM 4.1.3.1), which is what GLFW watches for its iconify callback.
// usage: tp3_wm_state WINDOW-ID iconic|normal
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <xcb/xcb.h>

int main(int argc, char** argv) {
    if (argc != 3 || (std::strcmp(argv[2], "iconic") != 0 && std::strcmp(argv[2], "normal") != 0)) {
        std::fprintf(stderr, "usage: tp3_wm_state WINDOW-ID iconic|normal\n");
        return 2;
    }
    const xcb_window_t window = xcb_window_t(std::strtoul(argv[1], nullptr, 0));
    const bool iconic = std::strcmp(argv[2], "iconic") == 0;
    xcb_connection_t* c = xcb_connect(nullptr, nullptr);
    if (xcb_connection_has_error(c)) {
        std::fprintf(stderr, "tp3_wm_state: cannot open the display\n");
        return 1;
    }
    xcb_intern_atom_reply_t* atom =
        xcb_intern_atom_reply(c, xcb_intern_atom(c, 0, 8, "WM_STATE"), nullptr);
    if (!atom) {
        std::fprintf(stderr, "tp3_wm_state: cannot intern WM_STATE\n");
        return 1;
    }
    if (iconic) xcb_unmap_window(c, window);
    else xcb_map_window(c, window);
    const uint32_t state[2] = {iconic ? 3u : 1u, 0};  // IconicState or NormalState, no icon window
    xcb_void_cookie_t set = xcb_change_property_checked(c, XCB_PROP_MODE_REPLACE, window, atom->atom,
                                                        atom->atom, 32, 2, state);
    xcb_generic_error_t* error = xcb_request_check(c, set);
    free(atom);
    const int rc = error ? 1 : 0;
    if (error) std::fprintf(stderr, "tp3_wm_state: X error %d\n", error->error_code);
    free(error);
    xcb_disconnect(c);
    return rc;
}
