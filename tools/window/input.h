// GLFW events turned into the controls table's tokens ("i", "SPACE", "LMB:3,-2", "WHEEL:1").
// The window only translates and queues; what a token does is decided by applyInput alone.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "scene/state.h"

struct GLFWwindow;

namespace tp3w {

// What the callbacks collected since the main loop last drained it.
// A token for the controls table, or a console line for input that maps to no token. Both go
// in one list so a slow frame's many events are answered in the order they came.
struct InputEvent {
    std::string text;  // for a drag, the token of its whole motion (what it adds up to)
    bool note = false;
    int dragButton = -1;  // a drag's GLFW button, and its motion so far
    double dx = 0, dy = 0;
    std::vector<std::pair<double, double>> moves;  // a drag's motion events, in order
};

struct InputQueue {
    std::vector<InputEvent> events;  // in the order the events came
    void token(std::string t) { events.push_back({std::move(t), false}); }
    void note(std::string line) { events.push_back({std::move(line), true}); }
    // Pointer motion with a button held: added to that button's drag when the events after it
    // are only drags (of other buttons, which commute with it), else queued as a new drag. The
    // main loop drains the queue once a frame, so a frame's motion is one drag per button
    // (printed once, applied by applyDrag) however many motion events the X server sent.
    void drag(int glfwButton, double dx, double dy);
    bool framebufferResized = false;
    // The framebuffer's size in pixels, read once and then kept by the callback, so a frame
    // costs no X round trip (glfwGetFramebufferSize asks the server every time).
    int framebufferWidth = 0, framebufferHeight = 0;
    bool iconified = false;  // minimised: the loop draws nothing until it is restored
    double cursorX = 0, cursorY = 0;  // last cursor position, window coordinates
    bool haveCursor = false;
};

// A drag event applied as its motion events one by one, as they came: a clamp (phi stops at
// +-90) makes the motion's sum go elsewhere (from phi 0, dy -300 then +30 ends at 80; their sum,
// -270, at 90). A motion applyInput refuses (a state out of range) is left out, as it would be
// alone. lines: each refusal's reason, then the final state's message once (if any motion went).
struct DragResult {
    tp3::State state;
    std::vector<std::string> lines;
    std::vector<std::string> applied;  // the motions taken, as --keys tokens (the frame log's)
};
DragResult applyDrag(const tp3::State& s, const InputEvent& drag);

// Installs the key, char, mouse button, cursor, scroll, framebuffer-size and iconify callbacks
// and reads the framebuffer size; the queue must outlive the window (it is the window's user
// pointer).
void installInputCallbacks(GLFWwindow* window, InputQueue* queue);

// The pure parts of the mapping (tested without a display):
// a printable character as its token: letters lower-cased (Caps Lock or Shift still give the
// command), other ASCII as typed; nothing for space (the key callback gives "SPACE"), control
// characters or non-ASCII.
std::optional<std::string> charToken(unsigned codepoint);
// SPACE, ESC and the arrows: the keys that have a token but no character.
std::optional<std::string> specialKeyToken(int glfwKey);
// Shift, Control, Alt, Super, the locks and Menu: pressed alone they mean nothing.
bool isModifierKey(int glfwKey);
// "LMB:dx,dy" for GLFW_MOUSE_BUTTON_LEFT, MMB middle, RMB right; nothing for other buttons.
std::optional<std::string> dragToken(int glfwButton, double dx, double dy);
std::string wheelToken(double yoffset);
// Whether token is one of the controls table's keys (so "unknown key" can be said up front).
bool isKnownKey(const std::string& token);

}  // namespace tp3w
