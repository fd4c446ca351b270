// The X side of the shared-memory present path: a connection of our own to the display GLFW
// opened (so the server's completion events come to us, not into GLFW's event loop, which would
// drop them), MIT-SHM segments the server reads the frames from, and ShmPutImage into the GLFW
// window. No Vulkan and no GLFW here.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include "window/faults.h"

struct xcb_connection_t;

namespace tp3w {

// How a pixel of the window's visual lies in memory (32 bits, the fourth byte unused).
enum class PixelOrder { BGRX, RGBX };

struct ShmSegment {
    int shmid = -1;
    uint8_t* data = nullptr;  // our mapping
    size_t size = 0;
    uint32_t seg = 0;   // the server's name for it (xcb_shm_seg_t); 0: not attached
    bool busy = false;  // a ShmPutImage from it is in flight: the server may still read it
};

// Two, so the server reads one frame while the next is drawn into the other.
constexpr size_t kShmSegments = 2;

struct X11Shm {
    xcb_connection_t* conn = nullptr;
    std::string display;  // its name, for messages
    uint32_t window = 0, gc = 0;
    uint8_t depth = 0;
    uint8_t completionEvent = 0;  // MIT-SHM's first event + ShmCompletion
    uint8_t badSegError = 0;      // MIT-SHM's first error + BadShmSeg
    PixelOrder order = PixelOrder::BGRX;
    std::array<ShmSegment, kShmSegments> segments{};
    // Called when the connection breaks, before X11Lost is thrown (the window program lets
    // Xlib report it, as it does when GLFW's own connection breaks first).
    std::function<void()> lost;
    Faults faults;  // the test seam's (window/faults.h): set before openX11Shm
    int puts = 0;   // ShmPutImage requests sent, for Faults::put
    int corePuts = 0;  // frames sent with core PutImage, for Faults::coreput
};

struct X11Lost : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The server refused one of our requests (an error event on our connection).
struct X11Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Opens the connection and checks that frames can go through MIT-SHM into window: the
// extension, a TrueColor visual with 8-bit channels in 32-bit pixels, and a test segment of
// firstBytes (the first frame's size, so a system limit below it is found here, where the
// swapchain can still be chosen) that the server attaches (it cannot on a remote display or
// from another IPC namespace). Returns why not, leaving x closed, or "" when it can.
std::string openX11Shm(X11Shm& x, const char* displayName, uint32_t window, size_t firstBytes);
// Detaches and frees the segments and closes the connection. The server handles requests in
// order, so one still reading a segment finishes before the detach: no wait is needed.
void closeX11Shm(X11Shm& x);

// (Re)creates every segment with at least `bytes`, rounded up to the page size and to
// `alignment` (a power of two, or 0). Throws std::runtime_error saying why (e.g. shmget's EINVAL
// over kernel.shmmax), with no segment left.
void resizeSegments(X11Shm& x, size_t bytes, size_t alignment);
// Detaches and frees the segments; the connection stays (for putPixels).
void freeSegments(X11Shm& x);
// After an X error on the segments: frees them and drops every event our earlier requests may
// still produce (a round trip makes the server answer them all first).
void dropSegments(X11Shm& x);
// Blocks until the server has finished reading segment i (its completion event). Throws
// X11Lost when the connection breaks, X11Error on an X error.
void waitForSegment(X11Shm& x, size_t i);
// Handles the events that came (completions, errors) without blocking; throws as waitForSegment.
void pollEvents(X11Shm& x);
// Sends width x height pixels of segment i (rows of width * 4 bytes) to the window at (0, 0)
// and asks for the completion event; does not wait.
void putSegment(X11Shm& x, size_t i, uint32_t width, uint32_t height);
// The fallback without shared memory: sends width x height pixels (rows of width * 4 bytes) to
// the window at (0, 0) inside the requests (core PutImage, in bands that fit the server's
// request length); the data is in our output buffer when it returns.
void putPixels(X11Shm& x, const uint8_t* pixels, uint32_t width, uint32_t height);

}  // namespace tp3w
