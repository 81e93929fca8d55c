// SPDX-License-Identifier: MIT
#include "viewer/InputReplay.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace shadelab::viewer {

namespace {

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> result;
    std::istringstream in(line.substr(0, line.find('#')));
    for (std::string word; in >> word;) {
        result.push_back(word);
    }
    return result;
}

class LineParser {
public:
    LineParser(const std::string& label, int lineNumber, std::vector<std::string> words)
        : where_(label + ":" + std::to_string(lineNumber) + ": "), words_(std::move(words)) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw ReplayError(where_ + message);
    }

    void expectCount(std::size_t count, const char* form) const {
        if (words_.size() != count) {
            fail("expected '" + std::string(form) + "', found " + std::to_string(words_.size()) +
                 " words");
        }
    }

    const std::string& word(std::size_t i) const { return words_[i]; }
    std::size_t size() const { return words_.size(); }

    int integer(std::size_t i, const char* what, int minimum) const {
        int value = 0;
        const std::string& text = words_[i];
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size() || value < minimum) {
            fail(std::string(what) + " '" + text +
                 "' is not a whole number >= " + std::to_string(minimum));
        }
        return value;
    }

    double number(std::size_t i, const char* what) const {
        try {
            std::size_t used = 0;
            const double value = std::stod(words_[i], &used);
            if (used == words_[i].size() && std::isfinite(value)) {
                return value;
            }
        } catch (const std::exception&) {
        }
        fail(std::string(what) + " '" + words_[i] + "' is not a number");
    }

    bool upDown(std::size_t i) const {
        if (words_[i] == "down") {
            return true;
        }
        if (words_[i] == "up") {
            return false;
        }
        fail("'" + words_[i] + "' should be 'down' or 'up'");
    }

private:
    std::string where_;
    std::vector<std::string> words_;
};

int parseButton(const LineParser& p, const std::string& button) {
    if (button == "left") {
        return 0;
    }
    if (button == "right") {
        return 1;
    }
    if (button == "middle") {
        return 2;
    }
    p.fail("unknown mouse button '" + button + "'; use left, right or middle");
}

// "FRAME click X Y [left|right|middle]": the cursor to (X, Y), a press and a release there,
// which the viewer takes as a click (a press and release without a drag).
std::vector<InputEvent> parseClick(const LineParser& p) {
    if (p.size() != 4 && p.size() != 5) {
        p.expectCount(5, "FRAME click X Y [left|right|middle]");
    }
    const double x = p.number(2, "X"), y = p.number(3, "Y");
    const int button = parseButton(p, p.size() == 5 ? p.word(4) : "left");
    return {{.kind = InputKind::CursorMove, .x = x, .y = y},
            {.kind = InputKind::MouseButton, .button = button, .pressed = true},
            {.kind = InputKind::MouseButton, .button = button, .pressed = false}};
}

InputEvent parseEvent(const LineParser& p) {
    InputEvent event;
    const std::string& what = p.word(1);
    if (what == "key") {
        p.expectCount(4, "FRAME key NAME down|up");
        const auto key = keyFromName(p.word(2));
        if (!key) {
            p.fail("unknown key '" + p.word(2) + "'; keys are " + keyNameList());
        }
        event.kind = InputKind::Key;
        event.key = *key;
        event.pressed = p.upDown(3);
    } else if (what == "mouse" && p.size() >= 3 && p.word(2) == "move") {
        p.expectCount(5, "FRAME mouse move X Y");
        event.kind = InputKind::CursorMove;
        event.x = p.number(3, "X");
        event.y = p.number(4, "Y");
    } else if (what == "mouse") {
        if (p.size() != 3 && p.size() != 4) {
            p.expectCount(4, "FRAME mouse down|up [left|right|middle]");
        }
        event.kind = InputKind::MouseButton;
        event.pressed = p.upDown(2);
        event.button = parseButton(p, p.size() == 4 ? p.word(3) : "left");
    } else if (what == "scroll") {
        p.expectCount(3, "FRAME scroll DY");
        event.kind = InputKind::Scroll;
        event.y = p.number(2, "DY");
    } else if (what == "resize") {
        p.expectCount(4, "FRAME resize WIDTH HEIGHT");
        event.kind = InputKind::Resize;
        event.x = p.integer(2, "WIDTH", 1);
        event.y = p.integer(3, "HEIGHT", 1);
    } else {
        p.fail("unknown event '" + what + "'; use key, mouse, click, scroll or resize");
    }
    return event;
}

} // namespace

InputReplay InputReplay::parse(std::string_view text, const std::string& label) {
    InputReplay replay;
    std::istringstream in{std::string(text)};
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        std::vector<std::string> parts = words(line);
        if (parts.empty()) {
            continue;
        }
        const LineParser p(label, lineNumber, std::move(parts));
        if (p.size() < 2) {
            p.fail("expected 'FRAME EVENT ...', e.g. '12 key W down'");
        }
        const int frame = p.integer(0, "FRAME", 0);
        if (frame < replay.lastFrame()) {
            // Out-of-order lines are almost always a typo, and sorting would hide it.
            p.fail("frame " + std::to_string(frame) + " comes after frame " +
                   std::to_string(replay.lastFrame()) + "; frames must not go backwards");
        }
        if (p.word(1) == "click") {
            for (const InputEvent& event : parseClick(p)) {
                replay.events_.push_back({frame, event});
            }
        } else {
            replay.events_.push_back({frame, parseEvent(p)});
        }
    }
    return replay;
}

InputReplay InputReplay::load(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw ReplayError(file.string() + ": cannot read the --input file");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), file.string());
}

std::vector<InputEvent> InputReplay::take(int frame) {
    std::vector<InputEvent> due;
    while (next_ < events_.size() && events_[next_].frame <= frame) {
        due.push_back(events_[next_++].event);
    }
    return due;
}

} // namespace shadelab::viewer
