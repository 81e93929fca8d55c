// SPDX-License-Identifier: MIT
// Parsing JSON into a document plus the position of every path in it (see PositionedJson.h).

#include "scene/loader/PositionedJson.h"

#include <algorithm>
#include <iterator>

#include "scene/loader/JsonPaths.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {
namespace {

using nlohmann::json;

// An input iterator over the text that publishes how far the parser has read.
class CountingIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator(const char* at, const char** cursor) : at_(at), cursor_(cursor) {}
    reference operator*() const { return *at_; }
    CountingIterator& operator++() {
        ++at_;
        *cursor_ = at_;
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator old = *this;
        ++*this;
        return old;
    }
    bool operator==(const CountingIterator& other) const { return at_ == other.at_; }
    bool operator!=(const CountingIterator& other) const { return at_ != other.at_; }

private:
    const char* at_;
    const char** cursor_;
};

class DocumentBuilder {
public:
    DocumentBuilder(std::string_view text, const char* const* cursor)
        : text_(text), cursor_(cursor) {}

    json document;
    Positions positions;
    std::optional<SyntaxError> error;

    // nlohmann's SAX interface.
    bool null() { return scalar(json(nullptr), literalStart(4)); }
    bool boolean(bool value) { return scalar(json(value), literalStart(value ? 4 : 5)); }
    bool number_integer(json::number_integer_t value) { return scalar(json(value), numberStart()); }
    bool number_unsigned(json::number_unsigned_t value) {
        return scalar(json(value), numberStart());
    }
    bool number_float(json::number_float_t value, const json::string_t&) {
        return scalar(json(value), numberStart());
    }
    bool string(json::string_t& value) { return scalar(json(value), stringStart()); }
    bool binary(json::binary_t&) { return true; } // not produced by the JSON parser
    bool start_object(std::size_t) { return open(json::object(), consumed() - 1); }
    bool start_array(std::size_t) { return open(json::array(), consumed() - 1); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(json::string_t& key) {
        Frame& frame = stack_.back();
        const std::size_t at = stringStart();
        if (positions.member(frame.id, key)) {
            error = SyntaxError{at, memberPath(positions.path(frame.id), key),
                                "duplicate key " + inQuotes(key) +
                                    "; each key may appear only once in an object"};
            return false;
        }
        frame.pending = positions.addMember(frame.id, key, at);
        frame.key = key;
        frame.hasKey = true;
        return true;
    }

    bool parse_error(std::size_t position, const std::string&, const json::exception& ex) {
        std::string message = ex.what();
        // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        if (!message.empty() && message.front() == '[') {
            const std::size_t close = message.find("] ");
            if (close != std::string::npos) {
                message.erase(0, close + 2);
            }
        }
        if (message.rfind("parse error", 0) == 0) {
            const std::size_t colon = message.find(": ");
            if (colon != std::string::npos) {
                message.erase(0, colon + 2);
            }
        }
        // The lexer's "last read" text can span several tokens; the position says enough.
        if (const std::size_t lastRead = message.find("; last read: ");
            lastRead != std::string::npos) {
            message.erase(lastRead);
            if (message.find("invalid literal") != std::string::npos) {
                message += "; a value is true, false, null, a number, a \"string\", [...] or {...}";
            }
        }
        // `position` counts the characters read, up to the end of the offending token (and one
        // past the end of the text at its end). Point at the token's first character.
        const std::size_t offset = tokenStart(position == 0 ? 0 : position - 1);
        error = SyntaxError{offset, currentPath(), message + "; the file must be valid JSON"};
        return false;
    }

private:
    struct Frame {
        json* value;
        std::size_t id; // in positions
        bool isArray;
        std::size_t index = 0;
        std::string key;         // the member being read, which json needs to place the value
        std::size_t pending = 0; // its entry in positions
        bool hasKey = false;
    };

    std::size_t consumed() const { return static_cast<std::size_t>(*cursor_ - text_.data()); }

    std::size_t literalStart(std::size_t length) const {
        return consumed() >= length ? consumed() - length : 0;
    }

    // The lexer reads one character past a number; walk back over it to the number's start.
    std::size_t numberStart() const {
        std::size_t at = consumed();
        while (at > 0 && !isNumberChar(text_[at - 1])) {
            --at;
        }
        while (at > 0 && isNumberChar(text_[at - 1])) {
            --at;
        }
        return at;
    }

    // Where the token that ends at `last` starts, for a syntax error. Read from the text
    // alone, never from the parser's message, whose wording may change between versions.
    std::size_t tokenStart(std::size_t last) const {
        if (last >= text_.size()) {
            return text_.size();
        }
        std::size_t at = last;
        if (text_[last] == '"') {
            at = stringStart(last + 1);
        } else if (isNumberChar(text_[last])) {
            while (at > 0 && isNumberChar(text_[at - 1])) {
                --at;
            }
        } else if (at > 0 && isWordChar(text_[at - 1])) {
            // A word the lexer gave up on ("tru}", "nul1"): it starts at its first letter.
            while (at > 0 && isWordChar(text_[at - 1])) {
                --at;
            }
        }
        return at;
    }

    static bool isWordChar(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_';
    }

    static bool isNumberChar(char c) {
        return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    }

    // The lexer stops right after the closing quote; find the opening one.
    std::size_t stringStart() const { return stringStart(consumed()); }
    std::size_t stringStart(std::size_t end) const {
        std::size_t at = end;
        if (at == 0) {
            return 0;
        }
        at -= 1; // the closing quote
        while (at > 0) {
            --at;
            if (text_[at] == '"') {
                std::size_t backslashes = 0;
                while (at > backslashes && text_[at - backslashes - 1] == '\\') {
                    ++backslashes;
                }
                if (backslashes % 2 == 0) {
                    return at;
                }
            }
        }
        return at;
    }

    std::string currentPath() const {
        if (stack_.empty()) {
            return "";
        }
        const Frame& frame = stack_.back();
        const std::string parent = positions.path(frame.id);
        if (frame.isArray) {
            return elementPath(parent, frame.index);
        }
        return frame.hasKey ? memberPath(parent, frame.key) : parent;
    }

    // Places a new value in its parent and returns where it lives, recording its position.
    json* place(json value, std::size_t at, std::size_t& id) {
        if (stack_.empty()) {
            id = positions.addRoot(at);
            document = std::move(value);
            return &document;
        }
        Frame& frame = stack_.back();
        if (frame.isArray) {
            ++frame.index;
            id = positions.addElement(frame.id, at);
            frame.value->push_back(std::move(value));
            return &frame.value->back();
        }
        id = frame.pending;
        positions.setValueOffset(id, at);
        frame.hasKey = false;
        json& slot = (*frame.value)[frame.key];
        slot = std::move(value);
        return &slot;
    }

    bool scalar(json value, std::size_t at) {
        std::size_t id = 0;
        place(std::move(value), at, id);
        return true;
    }

    bool open(json container, std::size_t at) {
        if (stack_.size() >= maxNestingDepth) {
            error = SyntaxError{at, currentPath(),
                                "nested deeper than " + std::to_string(maxNestingDepth) +
                                    " levels; a scene needs only a few, so remove the extra "
                                    "brackets"};
            return false;
        }
        const bool isArray = container.is_array();
        std::size_t id = 0;
        json* slot = place(std::move(container), at, id);
        stack_.push_back(Frame{slot, id, isArray, 0, {}, 0, false});
        return true;
    }

    bool close() {
        stack_.pop_back();
        return true;
    }

    std::string_view text_;
    const char* const* cursor_;
    std::vector<Frame> stack_;
};

} // namespace

PositionedJson parsePositionedJson(std::string_view text) {
    // The SAX parser reports no offsets for values, only for errors, so the builder watches
    // how far the parser's input iterator has got.
    const char* cursor = text.data();
    DocumentBuilder builder(text, &cursor);
    CountingIterator first(text.data(), &cursor);
    CountingIterator last(text.data() + text.size(), &cursor);
    json::sax_parse(first, last, &builder);
    return PositionedJson{std::move(builder.document), std::move(builder.positions),
                          std::move(builder.error)};
}

} // namespace shadelab::scene::loader
