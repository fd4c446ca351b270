// The window's event-to-token mapping: every key and gesture of the controls table can be
// produced from GLFW events, and what is produced means the same as the --keys token.
#include <gtest/gtest.h>
#include <GLFW/glfw3.h>
#include "controls/controls.h"
#include "io/state_json.h"
#include "window/input.h"

namespace {

using tp3w::charToken;
using tp3w::specialKeyToken;

// The GLFW keys without a character whose tokens the table knows.
const int kSpecialKeys[] = {GLFW_KEY_SPACE, GLFW_KEY_ESCAPE, GLFW_KEY_LEFT,
                            GLFW_KEY_RIGHT, GLFW_KEY_UP,     GLFW_KEY_DOWN};

bool producible(const std::string& token) {
    for (unsigned c = 0; c < 128; ++c)
        if (charToken(c) == token) return true;
    for (int key : kSpecialKeys)
        if (specialKeyToken(key) == token) return true;
    return false;
}

TEST(WindowInput, EveryTableKeyCanBeTyped) {
    for (const tp3::KeyEntry& k : tp3::controlsTable())
        for (const std::string& token : k.tokens) EXPECT_TRUE(producible(token)) << token;
}

TEST(WindowInput, EveryProducedKeyTokenIsKnownOrReportedUnknown) {
    for (unsigned c = 0; c < 128; ++c) {
        const auto token = charToken(c);
        if (!token) continue;
        if (tp3w::isKnownKey(*token)) {
            tp3::State s;
            try {
                tp3::applyInput(s, *token);
            } catch (const tp3::InputError& e) {
                // Known keys only fail for a feature not available yet, never as unknown.
                EXPECT_NE(std::string(e.what()).find("not available"), std::string::npos) << *token;
            }
        } else {
            EXPECT_THROW(tp3::applyInput(tp3::State{}, *token), tp3::InputError) << *token;
        }
    }
}

TEST(WindowInput, LettersAreLowerCasedAndSymbolsKeptAsTyped) {
    EXPECT_EQ(charToken('i'), "i");
    EXPECT_EQ(charToken('I'), "i");  // Caps Lock or Shift still give the command
    EXPECT_EQ(charToken('+'), "+");
    EXPECT_EQ(charToken('='), "=");
    EXPECT_EQ(charToken('/'), "/");
    EXPECT_EQ(charToken('.'), ".");
    EXPECT_EQ(charToken('['), "[");
    EXPECT_EQ(charToken(']'), "]");
    EXPECT_EQ(charToken('_'), "_");
    EXPECT_EQ(charToken('0'), "0");
}

TEST(WindowInput, SpaceControlAndNonAsciiHaveNoCharToken) {
    EXPECT_FALSE(charToken(' '));  // the key callback gives "SPACE", once
    EXPECT_FALSE(charToken('\t'));
    EXPECT_FALSE(charToken(127));
    EXPECT_FALSE(charToken(0xE9));  // é
}

TEST(WindowInput, SpecialKeys) {
    EXPECT_EQ(specialKeyToken(GLFW_KEY_SPACE), "SPACE");
    EXPECT_EQ(specialKeyToken(GLFW_KEY_ESCAPE), "ESC");
    EXPECT_EQ(specialKeyToken(GLFW_KEY_LEFT), "LEFT");
    EXPECT_EQ(specialKeyToken(GLFW_KEY_DOWN), "DOWN");
    EXPECT_FALSE(specialKeyToken(GLFW_KEY_A));  // printable: the char callback's
    EXPECT_FALSE(specialKeyToken(GLFW_KEY_F1));
    EXPECT_TRUE(tp3w::isModifierKey(GLFW_KEY_LEFT_SHIFT));
    EXPECT_FALSE(tp3w::isModifierKey(GLFW_KEY_F1));
}

TEST(WindowInput, EscAndQQuit) {
    EXPECT_TRUE(tp3::applyInput(tp3::State{}, *specialKeyToken(GLFW_KEY_ESCAPE)).quit);
    EXPECT_TRUE(tp3::applyInput(tp3::State{}, *charToken('q')).quit);
}

// A drag token from the window does exactly what the same --keys token does.
TEST(WindowInput, DragsAndWheelMatchTheirKeysTokens) {
    const tp3::State s;
    auto same = [&](const std::string& produced, const std::string& written) {
        EXPECT_EQ(produced, written);
        EXPECT_EQ(tp3::stateToJson(tp3::applyInput(s, produced).state),
                  tp3::stateToJson(tp3::applyInput(s, written).state));
    };
    same(*tp3w::dragToken(GLFW_MOUSE_BUTTON_LEFT, 30, -10), "LMB:30,-10");
    same(*tp3w::dragToken(GLFW_MOUSE_BUTTON_MIDDLE, 5, 5), "MMB:5,5");
    same(*tp3w::dragToken(GLFW_MOUSE_BUTTON_RIGHT, -20, 10.5), "RMB:-20,10.5");
    same(tp3w::wheelToken(-1), "WHEEL:-1");
    EXPECT_FALSE(tp3w::dragToken(GLFW_MOUSE_BUTTON_4, 1, 1));
}

// A frame's pointer motion is one token per button, applied and printed once.
std::vector<std::string> texts(const tp3w::InputQueue& q) {
    std::vector<std::string> t;
    for (const tp3w::InputEvent& e : q.events) t.push_back(e.text);
    return t;
}

TEST(WindowInput, AFramesMotionIsOneDragPerButton) {
    tp3w::InputQueue q;
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 3, -1);
    q.drag(GLFW_MOUSE_BUTTON_RIGHT, 1, 1);
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 4, 2);
    q.drag(GLFW_MOUSE_BUTTON_RIGHT, -2, 0.5);
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 1, 0);
    EXPECT_EQ(texts(q), (std::vector<std::string>{"LMB:8,1", "RMB:-1,1.5"}));
}

TEST(WindowInput, AKeyBetweenDragsKeepsTheOrder) {
    tp3w::InputQueue q;
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 3, 0);
    q.token("0");  // resets the rotation: the drags before and after it must not merge
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 5, 0);
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 1, 1);
    EXPECT_EQ(texts(q), (std::vector<std::string>{"LMB:3,0", "0", "LMB:6,1"}));
}

// The state the motion events give applied one by one, as --keys tokens.
tp3::State oneByOne(tp3::State s, const std::vector<std::pair<int, std::pair<double, double>>>& moves) {
    for (const auto& [button, d] : moves) {
        try {
            s = tp3::applyInput(s, *tp3w::dragToken(button, d.first, d.second)).state;
        } catch (const tp3::InputError&) {  // refused alone: the state stays
        }
    }
    return s;
}

tp3::State drained(tp3::State s, const tp3w::InputQueue& q) {
    for (const tp3w::InputEvent& e : q.events)
        if (e.dragButton >= 0) s = tp3w::applyDrag(s, e).state;
    return s;
}

TEST(WindowInput, AMergedDragMovesAsItsParts) {
    tp3w::InputQueue q;
    std::vector<std::pair<int, std::pair<double, double>>> moves;
    for (int i = 0; i < 7; ++i) {
        q.drag(GLFW_MOUSE_BUTTON_LEFT, 3, -6);
        moves.push_back({GLFW_MOUSE_BUTTON_LEFT, {3, -6}});
    }
    ASSERT_EQ(q.events.size(), 1u);
    EXPECT_EQ(tp3::stateToJson(drained(tp3::State{}, q)), tp3::stateToJson(oneByOne(tp3::State{}, moves)));
}

// phi stops at +-90: from 0, dy -300 takes it to 90 (not 100), then +30 to 80. The sum, -270,
// would give 90. The frame's drag must give what its motion events give one by one.
TEST(WindowInput, AMergedDragStopsAtPhisClampAsItsParts) {
    tp3w::InputQueue q;
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 0, -300);
    q.drag(GLFW_MOUSE_BUTTON_LEFT, 0, 30);
    ASSERT_EQ(q.events.size(), 1u);  // still one drag, printed once
    const tp3w::DragResult r = tp3w::applyDrag(tp3::State{}, q.events[0]);
    EXPECT_EQ(r.state.phi, 80.0f);
    EXPECT_EQ(r.lines, (std::vector<std::string>{"theta = 0, phi = 80"}));
    const tp3::State parts = oneByOne(tp3::State{}, {{GLFW_MOUSE_BUTTON_LEFT, {0, -300}},
                                                     {GLFW_MOUSE_BUTTON_LEFT, {0, 30}}});
    EXPECT_EQ(tp3::stateToJson(r.state), tp3::stateToJson(parts));
}

// Many motions of the three buttons, interleaved, back and forth across both of phi's ends:
// the queue's drags give the state of the events one by one, byte for byte.
TEST(WindowInput, InterleavedDragsAcrossTheClampsMatchTheEventsOneByOne) {
    tp3w::InputQueue q;
    std::vector<std::pair<int, std::pair<double, double>>> moves;
    const int buttons[] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_MIDDLE, GLFW_MOUSE_BUTTON_RIGHT};
    uint32_t seed = 12345;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    for (int i = 0; i < 400; ++i) {
        const int button = buttons[next() % 3];
        const double dx = double(int(next() % 161) - 80), dy = double(int(next() % 321) - 160);
        q.drag(button, dx, dy);
        moves.push_back({button, {dx, dy}});
        if (i % 50 == 49) q.token("SPACE");  // splits the drags; applies nothing here
    }
    tp3::State s;
    s.phi = 45;
    EXPECT_EQ(tp3::stateToJson(drained(s, q)), tp3::stateToJson(oneByOne(s, moves)));
}

// A motion refused alone (the light pushed past float range) is refused inside a merged drag
// too, and the motions around it still apply.
TEST(WindowInput, ARefusedMotionInADragIsLeftOutAsAlone) {
    tp3w::InputQueue q;
    q.drag(GLFW_MOUSE_BUTTON_RIGHT, 10, 0);
    q.drag(GLFW_MOUSE_BUTTON_RIGHT, 1e42, 0);
    q.drag(GLFW_MOUSE_BUTTON_RIGHT, 10, 0);
    ASSERT_EQ(q.events.size(), 1u);
    const tp3w::DragResult r = tp3w::applyDrag(tp3::State{}, q.events[0]);
    const tp3::State parts = oneByOne(tp3::State{}, {{GLFW_MOUSE_BUTTON_RIGHT, {10, 0}},
                                                     {GLFW_MOUSE_BUTTON_RIGHT, {1e42, 0}},
                                                     {GLFW_MOUSE_BUTTON_RIGHT, {10, 0}}});
    EXPECT_EQ(tp3::stateToJson(r.state), tp3::stateToJson(parts));
    ASSERT_EQ(r.lines.size(), 2u);
    EXPECT_NE(r.lines[0].find("invalid state"), std::string::npos) << r.lines[0];
    EXPECT_NE(r.lines[1].find("light position"), std::string::npos) << r.lines[1];
}

}  // namespace
