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
        const std::size_t offset = tokenStart(position == 0 ? 0 : position - 1, message);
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

    // Where the token that ends at `last` starts, for a syntax error.
    std::size_t tokenStart(std::size_t last, const std::string& message) const {
        if (last >= text_.size()) {
            return text_.size();
        }
        auto isDelimiter = [](char c) {
            return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '{' || c == '[' ||
                   c == ':' || c == ',' || c == '"';
        };
        std::size_t at = last;
        if (message.find("invalid literal") != std::string::npos) {
            while (at > 0 && !isDelimiter(text_[at - 1])) {
                --at;
            }
        } else if (text_[last] == '"') {
            at = stringStart(last + 1);
        } else if (isNumberChar(text_[last])) {
            while (at > 0 && isNumberChar(text_[at - 1])) {
                --at;
            }
        }
        return at;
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

std::string Positions::memberKey(std::size_t parent, std::string_view key) {
    std::string out = std::to_string(parent);
    out += ':';
    out += key;
    return out;
}

std::optional<std::size_t> Positions::member(std::size_t parent, std::string_view key) const {
    const auto it = members_.find(memberKey(parent, key));
    if (it == members_.end()) {
        return std::nullopt;
    }
    return it->second;
}

std::optional<std::size_t> Positions::element(std::size_t parent, std::size_t index) const {
    if (parent >= entries_.size() || entries_[parent].array == 0) {
        return std::nullopt;
    }
    const std::vector<std::uint32_t>& elements = arrays_[entries_[parent].array - 1];
    if (index >= elements.size()) {
        return std::nullopt;
    }
    return elements[index];
}

std::string Positions::path(std::size_t id) const {
    // Walk up to the root, then spell the path from the top down.
    std::vector<std::size_t> chain;
    for (std::size_t at = id; at != root && at < entries_.size(); at = entries_[at].parent) {
        chain.push_back(at);
    }
    std::string out;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const Entry& entry = entries_[*it];
        out = entry.isMember ? memberPath(out, keys_[entry.index]) : elementPath(out, entry.index);
    }
    return out;
}

std::size_t Positions::find(std::string_view path) const {
    std::size_t at = root;
    std::size_t i = 0;
    while (i < path.size()) {
        std::optional<std::size_t> next;
        if (path[i] == '.') {
            ++i;
            continue;
        }
        if (path[i] == '[' && i + 1 < path.size() && path[i + 1] == '"') {
            // ["a key"]: a JSON string, then ']'.
            std::size_t end = i + 2;
            while (end < path.size() && path[end] != '"') {
                end += path[end] == '\\' ? 2 : 1;
            }
            const json key = json::parse(path.substr(i + 1, end - i), nullptr, false);
            if (key.is_discarded() || !key.is_string()) {
                return at;
            }
            next = member(at, key.get<std::string>());
            i = end + 2;
        } else if (path[i] == '[') {
            std::size_t index = 0;
            std::size_t end = i + 1;
            for (; end < path.size() && path[end] >= '0' && path[end] <= '9'; ++end) {
                index = index * 10 + static_cast<std::size_t>(path[end] - '0');
            }
            next = element(at, index);
            i = end + 1;
        } else {
            const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
            next = member(at, path.substr(i, end - i));
            i = end;
        }
        if (!next) {
            return at;
        }
        at = *next;
    }
    return at;
}

std::size_t Positions::addRoot(std::size_t valueOffset) {
    entries_.clear();
    keys_.clear();
    arrays_.clear();
    members_.clear();
    const auto at = static_cast<std::uint32_t>(valueOffset);
    entries_.push_back(Entry{root, at, at, 0, 0, false});
    return root;
}

std::size_t Positions::addMember(std::size_t parent, std::string key, std::size_t keyOffset) {
    const auto id = static_cast<std::uint32_t>(entries_.size());
    const auto at = static_cast<std::uint32_t>(keyOffset);
    members_.emplace(memberKey(parent, key), id);
    entries_.push_back(Entry{static_cast<std::uint32_t>(parent), at, at,
                             static_cast<std::uint32_t>(keys_.size()), 0, true});
    keys_.push_back(std::move(key));
    return id;
}

std::size_t Positions::addElement(std::size_t parent, std::size_t valueOffset) {
    const auto id = static_cast<std::uint32_t>(entries_.size());
    if (entries_.at(parent).array == 0) {
        arrays_.emplace_back();
        entries_[parent].array = static_cast<std::uint32_t>(arrays_.size());
    }
    std::vector<std::uint32_t>& elements = arrays_[entries_[parent].array - 1];
    const auto index = static_cast<std::uint32_t>(elements.size());
    elements.push_back(id);
    const auto at = static_cast<std::uint32_t>(valueOffset);
    entries_.push_back(Entry{static_cast<std::uint32_t>(parent), at, at, index, 0, false});
    return id;
}

void Positions::setValueOffset(std::size_t id, std::size_t offset) {
    entries_.at(id).valueOffset = static_cast<std::uint32_t>(offset);
}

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

LineMap::LineMap(std::string_view text) : text_(text) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') {
            lineStarts_.push_back(i + 1);
        }
    }
}

std::pair<std::size_t, std::size_t> LineMap::lineColumn(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - lineStarts_.begin());
    const std::size_t start = lineStarts_[line - 1];
    std::size_t column = 1;
    for (std::size_t i = start; i < offset; ++i) {
        if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    return {line, column};
}
} // namespace shadelab::scene::loader
