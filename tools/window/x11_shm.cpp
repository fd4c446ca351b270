#include "window/x11_shm.h"
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <sys/ipc.h>
#include <sys/shm.h>
#include <unistd.h>
#include <xcb/shm.h>
#include <xcb/xcb.h>

namespace tp3w {
namespace {

template <class T>
using Reply = std::unique_ptr<T, decltype(&std::free)>;
template <class T>
Reply<T> own(T* reply) {
    return Reply<T>(reply, &std::free);
}

std::string errorName(const X11Shm& x, uint8_t code) {
    if (x.badSegError && code == x.badSegError) return "BadShmSeg";
    switch (code) {
        case XCB_ACCESS: return "BadAccess";
        case XCB_VALUE: return "BadValue";
        case XCB_REQUEST: return "BadRequest";
        case XCB_ALLOC: return "BadAlloc";
        case XCB_DRAWABLE: return "BadDrawable";
        case XCB_MATCH: return "BadMatch";
        default: return "X error " + std::to_string(code);
    }
}

const xcb_visualtype_t* findVisual(const xcb_setup_t* setup, xcb_visualid_t id) {
    for (auto s = xcb_setup_roots_iterator(setup); s.rem; xcb_screen_next(&s))
        for (auto d = xcb_screen_allowed_depths_iterator(s.data); d.rem; xcb_depth_next(&d))
            for (auto v = xcb_depth_visuals_iterator(d.data); v.rem; xcb_visualtype_next(&v))
                if (v.data->visual_id == id) return v.data;
    return nullptr;
}

// Why the window's pixels cannot be written as 32-bit BGRX or RGBX words, or "".
std::string checkVisual(X11Shm& x) {
    xcb_connection_t* c = x.conn;
    auto attributes = own(xcb_get_window_attributes_reply(c, xcb_get_window_attributes(c, x.window), nullptr));
    auto geometry = own(xcb_get_geometry_reply(c, xcb_get_geometry(c, x.window), nullptr));
    if (!attributes || !geometry) return "the window is not on this display";
    x.depth = geometry->depth;
    const xcb_setup_t* setup = xcb_get_setup(c);
    const xcb_visualtype_t* v = findVisual(setup, attributes->visual);
    if (!v || v->_class != XCB_VISUAL_CLASS_TRUE_COLOR || v->bits_per_rgb_value != 8)
        return "the window's visual is not 8-bit TrueColor";
    bool thirtyTwoBits = false;
    for (auto f = xcb_setup_pixmap_formats_iterator(setup); f.rem; xcb_format_next(&f))
        if (f.data->depth == x.depth) thirtyTwoBits = f.data->bits_per_pixel == 32;
    if (!thirtyTwoBits) return "the window's depth " + std::to_string(x.depth) + " has no 32-bit pixels";
    // The words are written by a little-endian CPU; the server must read them in that order.
    if (setup->image_byte_order != XCB_IMAGE_ORDER_LSB_FIRST || std::endian::native != std::endian::little)
        return "the X server's byte order differs from this CPU's";
    if (v->red_mask == 0xff0000 && v->green_mask == 0xff00 && v->blue_mask == 0xff) x.order = PixelOrder::BGRX;
    else if (v->red_mask == 0xff && v->green_mask == 0xff00 && v->blue_mask == 0xff0000) x.order = PixelOrder::RGBX;
    else return "the window's visual has neither BGRX nor RGBX pixels";
    return {};
}

void freeSegment(X11Shm& x, ShmSegment& s) {
    if (s.seg && x.conn) xcb_shm_detach(x.conn, s.seg);
    if (s.data) shmdt(s.data);
    if (s.shmid >= 0) shmctl(s.shmid, IPC_RMID, nullptr);  // already marked, unless attach failed
    s = ShmSegment{};
}

// A System V segment of bytes, attached by the server (read-only). Returns why not, or "".
std::string makeSegment(X11Shm& x, ShmSegment& s, size_t bytes) {
    s.size = bytes;
    if (x.faults.shmmax && bytes > x.faults.shmmax) errno = EINVAL;  // the test seam's limit
    else s.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
    if (s.shmid < 0) return std::string("shmget failed: ") + std::strerror(errno);
    void* data = shmat(s.shmid, nullptr, 0);
    if (data == reinterpret_cast<void*>(-1)) {
        const std::string why = std::string("shmat failed: ") + std::strerror(errno);
        freeSegment(x, s);
        return why;
    }
    s.data = static_cast<uint8_t*>(data);
    const xcb_shm_seg_t seg = xcb_generate_id(x.conn);
    if (auto error = own(xcb_request_check(x.conn, xcb_shm_attach_checked(x.conn, seg, uint32_t(s.shmid), 1)))) {
        freeSegment(x, s);
        return "the X server cannot attach our shared memory (" + errorName(x, error->error_code) +
               "): a remote display, or a sandbox with its own IPC namespace";
    }
    s.seg = seg;
    // Marked for removal now that both sides hold it: it goes when both detach, even after a crash.
    shmctl(s.shmid, IPC_RMID, nullptr);
    s.shmid = -1;
    return {};
}

[[noreturn]] void connectionBroke(X11Shm& x) {
    if (x.lost) x.lost();
    throw X11Lost("the X connection to " + x.display + " broke");
}

// Handles one event from our connection: a completion frees its segment; an error throws.
void handle(X11Shm& x, const xcb_generic_event_t& e) {
    if (e.response_type == 0) {
        const auto& error = reinterpret_cast<const xcb_generic_error_t&>(e);
        throw X11Error("X server error on the shared-memory present path: " +
                                 errorName(x, error.error_code) + " (request " +
                                 std::to_string(error.major_code) + "." + std::to_string(error.minor_code) + ")");
    }
    if ((e.response_type & 0x7f) != x.completionEvent) return;
    const auto& done = reinterpret_cast<const xcb_shm_completion_event_t&>(e);
    for (ShmSegment& s : x.segments)
        if (s.seg == done.shmseg) s.busy = false;
}

}  // namespace

std::string openX11Shm(X11Shm& x, const char* displayName, uint32_t window, size_t firstBytes) {
    x.display = displayName && *displayName ? displayName : "the display";
    x.conn = xcb_connect(displayName, nullptr);
    x.window = window;
    std::string why;
    if (xcb_connection_has_error(x.conn)) why = "cannot open a second connection to " + x.display;
    if (why.empty()) {
        const xcb_query_extension_reply_t* ext = xcb_get_extension_data(x.conn, &xcb_shm_id);
        if (!ext || !ext->present) why = "the X server " + x.display + " has no MIT-SHM extension";
        else {
            x.completionEvent = uint8_t(ext->first_event + XCB_SHM_COMPLETION);
            x.badSegError = uint8_t(ext->first_error + XCB_SHM_BAD_SEG);
        }
    }
    if (why.empty()) why = checkVisual(x);
    if (why.empty()) {
        const size_t page = size_t(sysconf(_SC_PAGESIZE));
        ShmSegment probe;
        why = makeSegment(x, probe, std::max(page, (firstBytes + page - 1) / page * page));
        freeSegment(x, probe);
    }
    if (why.empty()) {
        x.gc = xcb_generate_id(x.conn);
        const uint32_t noExposures = 0;
        xcb_create_gc(x.conn, x.gc, x.window, XCB_GC_GRAPHICS_EXPOSURES, &noExposures);
        xcb_flush(x.conn);
        return {};
    }
    closeX11Shm(x);
    return why;
}

void freeSegments(X11Shm& x) {
    for (ShmSegment& s : x.segments) freeSegment(x, s);
}

void dropSegments(X11Shm& x) {
    freeSegments(x);
    auto focus = own(xcb_get_input_focus_reply(x.conn, xcb_get_input_focus(x.conn), nullptr));
    if (!focus) connectionBroke(x);
    while (auto e = own(xcb_poll_for_event(x.conn))) {
    }
}

void closeX11Shm(X11Shm& x) {
    freeSegments(x);
    if (x.conn) {
        if (x.gc) xcb_free_gc(x.conn, x.gc);
        xcb_flush(x.conn);
        xcb_disconnect(x.conn);
    }
    x = X11Shm{};
}

void resizeSegments(X11Shm& x, size_t bytes, size_t alignment) {
    size_t unit = size_t(sysconf(_SC_PAGESIZE));
    if (alignment > unit) unit = alignment;
    bytes = (bytes + unit - 1) / unit * unit;
    freeSegments(x);
    for (ShmSegment& s : x.segments)
        if (const std::string why = makeSegment(x, s, bytes); !why.empty()) {
            freeSegments(x);
            throw std::runtime_error(why);
        }
}

void pollEvents(X11Shm& x) {
    while (auto e = own(xcb_poll_for_event(x.conn))) handle(x, *e);
    if (xcb_connection_has_error(x.conn)) connectionBroke(x);
}

void waitForSegment(X11Shm& x, size_t i) {
    ShmSegment& s = x.segments.at(i);
    // Completions that came already are taken without blocking, then the one still missing.
    pollEvents(x);
    while (s.busy) {
        auto e = own(xcb_wait_for_event(x.conn));
        if (!e) connectionBroke(x);
        handle(x, *e);
    }
    if (xcb_connection_has_error(x.conn)) connectionBroke(x);
}

void putSegment(X11Shm& x, size_t i, uint32_t width, uint32_t height) {
    ShmSegment& s = x.segments.at(i);
    // The test seam: a segment id the server never attached, which it answers with BadShmSeg.
    const bool fault = ++x.puts == x.faults.put;
    xcb_shm_put_image(x.conn, x.window, x.gc, uint16_t(width), uint16_t(height), 0, 0, uint16_t(width),
                      uint16_t(height), 0, 0, x.depth, XCB_IMAGE_FORMAT_Z_PIXMAP, 1,
                      fault ? xcb_generate_id(x.conn) : s.seg, 0);
    s.busy = true;
    if (xcb_flush(x.conn) <= 0) connectionBroke(x);
}

void putPixels(X11Shm& x, const uint8_t* pixels, uint32_t width, uint32_t height) {
    // The request length is in 4-byte units (BIG-REQUESTS raises it; xcb asks once); PutImage's
    // fixed part is 24 bytes.
    size_t request = size_t(xcb_get_maximum_request_length(x.conn)) * 4;
    if (x.faults.requestmax) request = std::min(request, x.faults.requestmax);
    const size_t limit = request - 24;
    const size_t row = size_t(width) * 4;
    // A row is at most 64 KiB (16384 pixels), under the protocol's least limit (256 KiB).
    if (row > limit) throw X11Error("a row of " + std::to_string(width) + " pixels exceeds an X request");
    const uint32_t band = uint32_t(std::max<size_t>(1, std::min<size_t>(height, limit / row)));
    // The test seam: a drawable id the server never made, which it answers with BadDrawable.
    const bool fault = ++x.corePuts == x.faults.coreput;
    const xcb_drawable_t drawable = fault ? xcb_generate_id(x.conn) : x.window;
    for (uint32_t y = 0; y < height; y += band) {
        const uint32_t rows = std::min(band, height - y);
        xcb_put_image(x.conn, XCB_IMAGE_FORMAT_Z_PIXMAP, drawable, x.gc, uint16_t(width), uint16_t(rows), 0,
                      int16_t(y), 0, x.depth, uint32_t(rows * row), pixels + y * row);
    }
    if (xcb_flush(x.conn) <= 0) connectionBroke(x);
}

}  // namespace tp3w
