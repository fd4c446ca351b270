#include "window/input.h"
#include <algorithm>
#include <cstdio>
#include <GLFW/glfw3.h>
#include "controls/controls.h"

namespace tp3w {
namespace {

InputQueue& queueOf(GLFWwindow* w) { return *static_cast<InputQueue*>(glfwGetWindowUserPointer(w)); }

std::string num(double v) {  // as the controls table prints: "3", "-2.5"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// A name for a key that has no character, for the "unknown key" line.
std::string keyLabel(int key) {
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25) return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
    switch (key) {
        case GLFW_KEY_ENTER: return "Enter";
        case GLFW_KEY_KP_ENTER: return "keypad Enter";
        case GLFW_KEY_TAB: return "Tab";
        case GLFW_KEY_BACKSPACE: return "Backspace";
        case GLFW_KEY_INSERT: return "Insert";
        case GLFW_KEY_DELETE: return "Delete";
        case GLFW_KEY_PAGE_UP: return "Page Up";
        case GLFW_KEY_PAGE_DOWN: return "Page Down";
        case GLFW_KEY_HOME: return "Home";
        case GLFW_KEY_END: return "End";
        case GLFW_KEY_PRINT_SCREEN: return "Print Screen";
        case GLFW_KEY_PAUSE: return "Pause";
        default: return "GLFW key " + std::to_string(key);
    }
}

void onKey(GLFWwindow* w, int key, int scancode, int action, int) {
    if (action == GLFW_RELEASE) return;
    InputQueue& q = queueOf(w);
    if (const auto token = specialKeyToken(key)) {
        // Holding an arrow keeps moving the light; SPACE and ESC act once per press.
        const bool repeats = key != GLFW_KEY_SPACE && key != GLFW_KEY_ESCAPE;
        if (action == GLFW_PRESS || repeats) q.token(*token);
        return;
    }
    if (action != GLFW_PRESS || isModifierKey(key)) return;
    // A key with a name on this layout is printable: the char callback gives its token, so
    // '+' or '/' work wherever the layout puts them.
    if (glfwGetKeyName(key, scancode)) return;
    q.note("unknown key (" + keyLabel(key) + ")");
}

void onChar(GLFWwindow* w, unsigned codepoint) {
    InputQueue& q = queueOf(w);
    const auto token = charToken(codepoint);
    if (!token) {
        if (codepoint != ' ') {
            char buf[32];
            std::snprintf(buf, sizeof buf, "unknown key (U+%04X)", codepoint);
            q.note(buf);
        }
        return;
    }
    if (!isKnownKey(*token)) {
        q.note("unknown key '" + *token + "'");
        return;
    }
    q.token(*token);
}

void onMouseButton(GLFWwindow* w, int, int action, int) {
    // A drag is measured from where the button went down: the last position the events gave.
    // (glfwGetCursorPos would give where the pointer is now, after motion still queued.)
    InputQueue& q = queueOf(w);
    if (action != GLFW_PRESS || q.haveCursor) return;
    glfwGetCursorPos(w, &q.cursorX, &q.cursorY);
    q.haveCursor = true;
}

void onCursor(GLFWwindow* w, double x, double y) {
    InputQueue& q = queueOf(w);
    const double dx = x - q.cursorX, dy = y - q.cursorY;
    const bool moved = q.haveCursor && (dx != 0 || dy != 0);
    q.cursorX = x;
    q.cursorY = y;
    q.haveCursor = true;
    if (!moved) return;
    for (int button : {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_MIDDLE, GLFW_MOUSE_BUTTON_RIGHT})
        if (glfwGetMouseButton(w, button) == GLFW_PRESS) q.drag(button, dx, dy);
}

void onScroll(GLFWwindow* w, double, double yoffset) {
    if (yoffset != 0) queueOf(w).token(wheelToken(yoffset));
}

void onFramebufferSize(GLFWwindow* w, int width, int height) {
    InputQueue& q = queueOf(w);
    q.framebufferResized = true;
    q.framebufferWidth = width;
    q.framebufferHeight = height;
}

void onIconify(GLFWwindow* w, int iconified) { queueOf(w).iconified = iconified == GLFW_TRUE; }

}  // namespace

void installInputCallbacks(GLFWwindow* window, InputQueue* queue) {
    glfwSetWindowUserPointer(window, queue);
    glfwSetKeyCallback(window, onKey);
    glfwSetCharCallback(window, onChar);
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetScrollCallback(window, onScroll);
    glfwSetFramebufferSizeCallback(window, onFramebufferSize);
    glfwSetWindowIconifyCallback(window, onIconify);
    glfwGetFramebufferSize(window, &queue->framebufferWidth, &queue->framebufferHeight);
}

void InputQueue::drag(int button, double dx, double dy) {
    for (auto e = events.rbegin(); e != events.rend() && e->dragButton >= 0; ++e)
        if (e->dragButton == button) {
            e->dx += dx;
            e->dy += dy;
            e->text = *dragToken(button, e->dx, e->dy);
            e->moves.emplace_back(dx, dy);
            return;
        }
    if (const auto t = dragToken(button, dx, dy)) events.push_back({*t, false, button, dx, dy, {{dx, dy}}});
}

DragResult applyDrag(const tp3::State& s, const InputEvent& drag) {
    DragResult r{s, {}};
    std::string message;
    for (const auto& [dx, dy] : drag.moves) {
        try {
            const std::string token = *dragToken(drag.dragButton, dx, dy);
            const tp3::InputResult one = tp3::applyInput(r.state, token);
            r.state = one.state;
            message = one.message;
            r.applied.push_back(token);
        } catch (const tp3::InputError& e) {
            r.lines.push_back(e.what());
        }
    }
    if (!message.empty()) r.lines.push_back(message);
    return r;
}

std::optional<std::string> charToken(unsigned codepoint) {
    if (codepoint <= ' ' || codepoint >= 127) return std::nullopt;
    char c = char(codepoint);
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return std::string(1, c);
}

std::optional<std::string> specialKeyToken(int key) {
    switch (key) {
        case GLFW_KEY_SPACE: return "SPACE";
        case GLFW_KEY_ESCAPE: return "ESC";
        case GLFW_KEY_LEFT: return "LEFT";
        case GLFW_KEY_RIGHT: return "RIGHT";
        case GLFW_KEY_UP: return "UP";
        case GLFW_KEY_DOWN: return "DOWN";
        default: return std::nullopt;
    }
}

bool isModifierKey(int key) {
    switch (key) {
        case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT:
        case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL:
        case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT:
        case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER:
        case GLFW_KEY_CAPS_LOCK: case GLFW_KEY_NUM_LOCK: case GLFW_KEY_SCROLL_LOCK:
        case GLFW_KEY_MENU:
            return true;
        default:
            return false;
    }
}

std::optional<std::string> dragToken(int button, double dx, double dy) {
    const char* name = button == GLFW_MOUSE_BUTTON_LEFT     ? "LMB"
                       : button == GLFW_MOUSE_BUTTON_MIDDLE ? "MMB"
                       : button == GLFW_MOUSE_BUTTON_RIGHT  ? "RMB"
                                                            : nullptr;
    if (!name) return std::nullopt;
    return std::string(name) + ":" + num(dx) + "," + num(dy);
}

std::string wheelToken(double yoffset) { return "WHEEL:" + num(yoffset); }

bool isKnownKey(const std::string& token) {
    for (const tp3::KeyEntry& k : tp3::controlsTable())
        if (std::find(k.tokens.begin(), k.tokens.end(), token) != k.tokens.end()) return true;
    return false;
}

}  // namespace tp3w
