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
    PixelOrder order = PixelOrder::BGRX;
    std::array<ShmSegment, kShmSegments> segments{};
    // Called when the connection breaks, before X11Lost is thrown (the window program lets
    // Xlib report it, as it does when GLFW's own connection breaks first).
    std::function<void()> lost;
};

struct X11Lost : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Opens the connection and checks that frames can go through MIT-SHM into window: the
// extension, a TrueColor visual with 8-bit channels in 32-bit pixels, and a test segment that
// the server attaches (it cannot on a remote display or from another IPC namespace). Returns
// why not, leaving x closed, or "" when it can.
std::string openX11Shm(X11Shm& x, const char* displayName, uint32_t window);
// Detaches and frees the segments and closes the connection. The server handles requests in
// order, so one still reading a segment finishes before the detach: no wait is needed.
void closeX11Shm(X11Shm& x);

// (Re)creates every segment with at least `bytes`, rounded up to the page size and to
// `alignment` (a power of two, or 0). Throws std::runtime_error.
void resizeSegments(X11Shm& x, size_t bytes, size_t alignment);
// Blocks until the server has finished reading segment i (its completion event). Throws
// X11Lost when the connection breaks, std::runtime_error on an X error.
void waitForSegment(X11Shm& x, size_t i);
// Sends width x height pixels of segment i (rows of width * 4 bytes) to the window at (0, 0)
// and asks for the completion event; does not wait.
void putSegment(X11Shm& x, size_t i, uint32_t width, uint32_t height);

}  // namespace tp3w
