// The scene-file loader, format 1 (docs/scene-format.md).
//
// Two stages:
//  1. One SAX pass of nlohmann::json over the text builds the document and, for every JSON path
//     (e.g. "objects[2].material.h"), records the byte offset where its value and its key start.
//     Syntax errors and duplicate keys are reported here, with the path being parsed.
//  2. The validator walks the document, converts it into a Scene and reports every violation of
//     the format as FILE:LINE:COLUMN: PATH: problem; hint, with the position from stage 1.

#include "scene/SceneLoader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "geometry/Meshes.h"
#include "lighting/Registry.h"
#include "scene/Suggestions.h"

namespace shadelab::scene {
namespace {

using nlohmann::json;
using namespace std::string_literals;

// ---------------------------------------------------------------------------------------------
// Small text helpers

std::string formatNumber(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string inQuotes(std::string_view text) {
    return "'" + std::string(text) + "'";
}

std::string joinQuoted(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        out += (i == 0 ? "" : ", ") + inQuotes(items[i]);
    }
    return out;
}

// "did you mean 'x'? valid ones are: ..." as the hint after an unknown word.
std::string suggestion(std::string_view word, const std::vector<std::string>& options,
                       std::string_view what) {
    // SCENE_FORMAT.md promises the nearest valid word for every unknown one, even a far one;
    // the full list follows, for when the nearest is not what was meant.
    std::string hint;
    if (const std::string best = nearestWord(word, options); !best.empty()) {
        hint = "did you mean " + inQuotes(best) + "? ";
    }
    return hint + std::string(what) + " are: " + joinQuoted(options);
}

bool isPlainKey(std::string_view key) {
    if (key.empty()) {
        return false;
    }
    return std::all_of(key.begin(), key.end(), [](unsigned char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
    });
}

std::string memberPath(const std::string& parent, std::string_view key) {
    if (isPlainKey(key)) {
        return parent.empty() ? std::string(key) : parent + "." + std::string(key);
    }
    return parent + "[" + json(std::string(key)).dump() + "]";
}

std::string elementPath(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string displayPath(const std::string& path) {
    return path.empty() ? "(top level)" : path;
}

// ---------------------------------------------------------------------------------------------
// Stage 1: the SAX pass that builds the document and the map from JSON paths to offsets.

struct Positions {
    std::unordered_map<std::string, std::size_t> value; // where the value at a path starts
    std::unordered_map<std::string, std::size_t> key;   // where its key starts (object members)
};

// Maps byte offsets to 1-based line and column. Columns count characters (UTF-8 code points).
class LineMap {
public:
    explicit LineMap(std::string_view text) : text_(text) {
        lineStarts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '\n') {
                lineStarts_.push_back(i + 1);
            }
        }
    }

    std::pair<std::size_t, std::size_t> lineColumn(std::size_t offset) const {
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

private:
    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
};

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

struct SyntaxError {
    std::size_t offset;
    std::string path;
    std::string message;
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
        const std::string path = memberPath(frame.path, key);
        if (!frame.keys.insert(key).second) {
            error = SyntaxError{at, path,
                                "duplicate key " + inQuotes(key) +
                                    "; each key may appear only once in an object"};
            return false;
        }
        positions.key[path] = at;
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
        std::string path;
        bool isArray;
        std::size_t index = 0;
        std::string key;
        bool hasKey = false;
        std::set<std::string> keys;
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
        if (frame.isArray) {
            return elementPath(frame.path, frame.index);
        }
        return frame.hasKey ? memberPath(frame.path, frame.key) : frame.path;
    }

    // Places a new value in its parent and returns where it lives, recording its path.
    json* place(json value, std::size_t at, std::string& path) {
        if (stack_.empty()) {
            path.clear();
            positions.value[path] = at;
            document = std::move(value);
            return &document;
        }
        Frame& frame = stack_.back();
        if (frame.isArray) {
            path = elementPath(frame.path, frame.index++);
            positions.value[path] = at;
            frame.value->push_back(std::move(value));
            return &frame.value->back();
        }
        path = memberPath(frame.path, frame.key);
        frame.hasKey = false;
        positions.value[path] = at;
        json& slot = (*frame.value)[frame.key];
        slot = std::move(value);
        return &slot;
    }

    bool scalar(json value, std::size_t at) {
        std::string path;
        place(std::move(value), at, path);
        return true;
    }

    bool open(json container, std::size_t at) {
        const bool isArray = container.is_array();
        std::string path;
        json* slot = place(std::move(container), at, path);
        stack_.push_back(Frame{slot, path, isArray, 0, {}, false, {}});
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

// ---------------------------------------------------------------------------------------------
// Stage 2: validation and conversion.

std::string typeName(const json& value) {
    switch (value.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
        std::string text = value.get<std::string>();
        if (text.size() > 40) {
            text = text.substr(0, 37) + "...";
        }
        return "a string (" + json(text).dump() + ")";
    }
    case json::value_t::array:
        return "an array of " + std::to_string(value.size()) +
               (value.size() == 1 ? " element" : " elements");
    case json::value_t::object:
        return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
        return "the number " + formatNumber(value.get<double>());
    default:
        return "an unsupported value";
    }
}

// A value of the document together with its path, so every check can say where it failed.
struct Node {
    const json& value;
    std::string path;
};

struct ParamSpec {
    enum class Kind { Color, Scalar, Distribution };
    std::string_view key;
    Kind kind;
    double min;
    bool minExclusive;
    double max; // inclusive; infinity for none
    glm::vec3 lighting::Material::*color = nullptr;
    float lighting::Material::*scalar = nullptr;
};

constexpr double unbounded = std::numeric_limits<double>::infinity();

using M = lighting::Material;
using K = ParamSpec::Kind;
const std::array<ParamSpec, 14> parameterSpecs{{
    {"ra", K::Color, 0, false, unbounded, &M::ra, nullptr},
    {"rd", K::Color, 0, false, unbounded, &M::rd, nullptr},
    {"rs", K::Color, 0, false, unbounded, &M::rs, nullptr},
    {"h", K::Scalar, 0, false, unbounded, nullptr, &M::h},
    {"roughness", K::Scalar, 0, true, 1, nullptr, &M::roughness},
    {"f0", K::Color, 0, false, 1, &M::f0, nullptr},
    {"distribution", K::Distribution, 0, false, 0, nullptr, nullptr},
    {"smoothness", K::Scalar, 0, false, 1, nullptr, &M::smoothness},
    {"metalness", K::Scalar, 0, false, 1, nullptr, &M::metalness},
    {"transparency", K::Scalar, 0, false, 1, nullptr, &M::transparency},
    {"alphaX", K::Scalar, 0, true, unbounded, nullptr, &M::alphaX},
    {"alphaY", K::Scalar, 0, true, unbounded, nullptr, &M::alphaY},
    {"nu", K::Scalar, 0, false, unbounded, nullptr, &M::nu},
    {"nv", K::Scalar, 0, false, unbounded, nullptr, &M::nv},
}};

const ParamSpec* findParameter(std::string_view key) {
    for (const ParamSpec& spec : parameterSpecs) {
        if (spec.key == key) {
            return &spec;
        }
    }
    return nullptr;
}

// The keys a material may have: model, shading and every parameter of every model.
const std::vector<std::string>& materialKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> list{"model", "shading"};
        for (const lighting::ModelInfo& info : lighting::models()) {
            for (std::string_view parameter : info.parameters) {
                if (std::find(list.begin(), list.end(), parameter) == list.end()) {
                    list.emplace_back(parameter);
                }
            }
        }
        return list;
    }();
    return keys;
}

std::string rangeText(double min, bool minExclusive, double max) {
    const std::string low = (minExclusive ? "> " : ">= ") + formatNumber(min);
    if (std::isinf(max)) {
        return "must be " + low;
    }
    if (!minExclusive) {
        return "must be in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    }
    return "must be " + low + " and <= " + formatNumber(max);
}

class Loader {
public:
    Loader(std::string_view text, std::string fileLabel, std::filesystem::path baseDirectory)
        : text_(text), label_(std::move(fileLabel)), base_(std::move(baseDirectory)), lines_(text) {
    }

    Scene run();

private:
    // -- errors --------------------------------------------------------------------------------
    [[noreturn]] void failAt(std::size_t offset, const std::string& path,
                             const std::string& message) const {
        const auto [line, column] = lines_.lineColumn(offset);
        throw SceneError(label_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         displayPath(path) + ": " + message);
    }
    [[noreturn]] void fail(const Node& node, const std::string& message) const {
        failAt(valueOffset(node.path), node.path, message);
    }
    [[noreturn]] void failKey(const std::string& path, const std::string& message) const {
        const auto it = positions_.key.find(path);
        failAt(it != positions_.key.end() ? it->second : valueOffset(path), path, message);
    }
    std::size_t valueOffset(const std::string& path) const {
        const auto it = positions_.value.find(path);
        return it != positions_.value.end() ? it->second : 0;
    }
    [[noreturn]] void wrongType(const Node& node, const std::string& expected) const {
        fail(node, "expected " + expected + ", got " + typeName(node.value));
    }

    // -- structure -----------------------------------------------------------------------------
    Node member(const Node& object, std::string_view key) const {
        return Node{object.value.at(std::string(key)), memberPath(object.path, key)};
    }
    Node element(const Node& array, std::size_t index) const {
        return Node{array.value.at(index), elementPath(array.path, index)};
    }
    bool has(const Node& object, std::string_view key) const {
        return object.value.contains(std::string(key));
    }
    void requireObject(const Node& node, const std::string& what) const {
        if (!node.value.is_object()) {
            wrongType(node, what);
        }
    }
    void requireArray(const Node& node, const std::string& what) const {
        if (!node.value.is_array()) {
            wrongType(node, what);
        }
    }
    Node require(const Node& object, std::string_view key, const std::string& hint) const {
        if (!has(object, key)) {
            fail(object, "missing required key " + inQuotes(key) + "; " + hint);
        }
        return member(object, key);
    }
    void checkKeys(const Node& object, const std::vector<std::string>& allowed,
                   const std::string& context) const {
        for (const auto& item : object.value.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
                failKey(memberPath(object.path, item.key()),
                        "unknown key" + context + "; " +
                            suggestion(item.key(), allowed, "valid keys here"));
            }
        }
    }

    // -- values --------------------------------------------------------------------------------
    double number(const Node& node) const {
        if (!node.value.is_number()) {
            wrongType(node, "a number");
        }
        const double value = node.value.get<double>();
        if (!std::isfinite(value)) {
            fail(node, "must be a finite number, got " + formatNumber(value));
        }
        return value;
    }
    float toFloat(const Node& node) const {
        const double value = number(node);
        if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
            fail(node, "is too large, got " + formatNumber(value) + "; use a value below 3.4e38");
        }
        return static_cast<float>(value);
    }
    float ranged(const Node& node, double min, bool minExclusive, double max) const {
        const float value = toFloat(node);
        const double v = value;
        const bool tooLow = minExclusive ? !(v > min) : !(v >= min);
        if (tooLow || v > max) {
            fail(node, rangeText(min, minExclusive, max) + ", got " +
                           formatNumber(node.value.get<double>()));
        }
        return value;
    }
    long long integer(const Node& node, long long min, long long max) const {
        if (!node.value.is_number()) {
            wrongType(node, "an integer");
        }
        const double value = node.value.get<double>();
        if (!std::isfinite(value) || std::floor(value) != value) {
            fail(node, "must be a whole number, got " + formatNumber(value));
        }
        if (value < static_cast<double>(min) || value > static_cast<double>(max)) {
            fail(node, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                           "], got " + formatNumber(value));
        }
        return static_cast<long long>(value);
    }
    std::string string(const Node& node) const {
        if (!node.value.is_string()) {
            wrongType(node, "a string");
        }
        return node.value.get<std::string>();
    }
    glm::vec3 vec3(const Node& node) const {
        if (!node.value.is_array() || node.value.size() != 3) {
            wrongType(node, "an array of 3 numbers [x, y, z]");
        }
        return {toFloat(element(node, 0)), toFloat(element(node, 1)), toFloat(element(node, 2))};
    }
    glm::vec3 nonZeroVec3(const Node& node, const std::string& what) const {
        const glm::vec3 v = vec3(node);
        if (v == glm::vec3(0.0f)) {
            fail(node, "must not be zero; give " + what + " a non-zero length, e.g. [0, 1, 0]");
        }
        return v;
    }
    // A colour: [r, g, b] or one number for a grey, each component in [min, max].
    glm::vec3 color(const Node& node, double min, double max) const {
        if (node.value.is_number()) {
            return glm::vec3(ranged(node, min, false, max));
        }
        if (!node.value.is_array() || node.value.size() != 3) {
            wrongType(node, "a colour: [r, g, b] or one number");
        }
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) {
            c[i] = ranged(element(node, static_cast<std::size_t>(i)), min, false, max);
        }
        return c;
    }
    template <typename T>
    T choice(const Node& node, const std::vector<std::pair<std::string, T>>& options,
             const std::string& what) const {
        const std::string name = string(node);
        std::vector<std::string> names;
        for (const auto& [optionName, value] : options) {
            if (optionName == name) {
                return value;
            }
            names.push_back(optionName);
        }
        fail(node, "unknown " + what + " " + inQuotes(name) + "; " +
                       suggestion(name, names, "valid " + what + "s"));
    }

    // -- sections ------------------------------------------------------------------------------
    std::string defaultName() const;
    void readFormat(const Node& root) const;
    void readCamera(const Node& node, Scene& scene) const;
    Light readLight(const Node& node) const;
    lighting::Material readMaterial(const Node& node) const;
    Object readObject(const Node& node, const std::map<std::string, lighting::Material>& named);
    std::shared_ptr<const geometry::MeshData> readMesh(const Node& node, std::string& label);
    Transform readTransform(const Node& node) const;

    std::string_view text_;
    std::string label_;
    std::filesystem::path base_;
    LineMap lines_;
    Positions positions_;
    std::unordered_map<std::string, std::shared_ptr<const geometry::MeshData>> meshes_;
};

std::string Loader::defaultName() const {
    const std::string prefix = "built-in scene '";
    if (label_.rfind(prefix, 0) == 0 && label_.size() > prefix.size() && label_.back() == '\'') {
        return label_.substr(prefix.size(), label_.size() - prefix.size() - 1);
    }
    std::string stem = std::filesystem::path(label_).stem().string();
    return stem.empty() ? "scene" : stem;
}

void Loader::readFormat(const Node& root) const {
    if (!has(root, "format")) {
        return;
    }
    const Node node = member(root, "format");
    if (!node.value.is_number()) {
        wrongType(node, "the format revision 1");
    }
    const double revision = node.value.get<double>();
    if (revision != 1.0) {
        fail(node, "unsupported format revision " + formatNumber(revision) +
                       "; this version of shadelab reads format 1, so write \"format\": 1");
    }
}

void Loader::readCamera(const Node& node, Scene& scene) const {
    requireObject(node, "an object with the camera's \"eye\" and \"target\"");
    checkKeys(node, {"eye", "target", "up", "fovY", "near", "far"}, " in the camera");
    CameraDesc desc;
    desc.eye = vec3(require(node, "eye", "add \"eye\": [x, y, z], where the camera is"));
    const Node target = require(node, "target", "add \"target\": [x, y, z], the point it looks at");
    desc.target = vec3(target);
    if (desc.target == desc.eye) {
        fail(target, "must differ from eye; move the target or the eye");
    }
    if (has(node, "up")) {
        const Node up = member(node, "up");
        desc.up = nonZeroVec3(up, "up");
        const glm::vec3 view = glm::normalize(desc.target - desc.eye);
        if (glm::length(glm::cross(glm::normalize(desc.up), view)) < 1e-6f) {
            fail(up, "is parallel to the viewing direction (target - eye); choose an up vector "
                     "that is not, e.g. [0, 0, -1] for a camera looking straight down");
        }
    } else {
        const glm::vec3 view = glm::normalize(desc.target - desc.eye);
        if (glm::length(glm::cross(desc.up, view)) < 1e-6f) {
            fail(target, "the default up [0, 1, 0] is parallel to the viewing direction; add an "
                         "\"up\" vector to the camera, e.g. [0, 0, -1]");
        }
    }
    if (has(node, "fovY")) {
        const Node fov = member(node, "fovY");
        desc.fovYDegrees = toFloat(fov);
        if (!(desc.fovYDegrees > 0.0f && desc.fovYDegrees < 180.0f)) {
            fail(fov, "must be strictly between 0 and 180 degrees, got " +
                          formatNumber(fov.value.get<double>()));
        }
    }
    if (has(node, "near")) {
        const Node nearNode = member(node, "near");
        desc.near = toFloat(nearNode);
        if (!(desc.near > 0.0f)) {
            fail(nearNode, "must be > 0, got " + formatNumber(nearNode.value.get<double>()));
        }
    }
    if (has(node, "far")) {
        desc.far = toFloat(member(node, "far"));
    }
    if (!(desc.far > desc.near)) {
        if (has(node, "far")) {
            fail(member(node, "far"), "must be greater than near (" + formatNumber(desc.near) +
                                          "), got " + formatNumber(desc.far));
        }
        fail(member(node, "near"), "must be less than far (default " + formatNumber(desc.far) +
                                       "), got " + formatNumber(desc.near) + "; set \"far\" too");
    }
    scene.camera.setDesc(desc);
    scene.camera.setAspectRatio(scene.size.aspectRatio());
}

Light Loader::readLight(const Node& node) const {
    requireObject(node, "a light object, e.g. {\"type\": \"point\", \"position\": [0, 0, 0]}");
    const Node typeNode = require(node, "type", "add \"type\": \"point\" or \"directional\"");
    const LightType type = choice<LightType>(
        typeNode, {{"point", LightType::Point}, {"directional", LightType::Directional}},
        "light type");
    const std::vector<std::string> pointKeys{"type", "position", "color", "attenuation"};
    const std::vector<std::string> directionalKeys{"type", "direction", "color"};
    const auto& allowed = type == LightType::Point ? pointKeys : directionalKeys;
    const auto& other = type == LightType::Point ? directionalKeys : pointKeys;
    for (const auto& item : node.value.items()) {
        if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) {
            continue;
        }
        const std::string path = memberPath(node.path, item.key());
        if (std::find(other.begin(), other.end(), item.key()) != other.end()) {
            failKey(path, "unknown key for a " +
                              std::string(type == LightType::Point ? "point" : "directional") +
                              " light; " + inQuotes(item.key()) + " belongs to " +
                              (type == LightType::Point ? "directional" : "point") +
                              " lights; valid keys here are: " + joinQuoted(allowed));
        }
        failKey(path, "unknown key; " + suggestion(item.key(), allowed, "valid keys here"));
    }
    Light light;
    light.type = type;
    if (has(node, "color")) {
        light.color = color(member(node, "color"), 0.0, unbounded);
    }
    if (type == LightType::Point) {
        light.position = vec3(require(node, "position", "add \"position\": [x, y, z]"));
        if (has(node, "attenuation")) {
            const Node att = member(node, "attenuation");
            if (!att.value.is_array() || att.value.size() != 3) {
                wrongType(att, "an array of 3 numbers [kc, kl, kq]");
            }
            for (int i = 0; i < 3; ++i) {
                light.attenuation[i] =
                    ranged(element(att, static_cast<std::size_t>(i)), 0.0, false, unbounded);
            }
            if (light.attenuation == glm::vec3(0.0f)) {
                fail(att, "kc, kl and kq must not all be 0; use [1, 0, 0] for no attenuation");
            }
        }
    } else {
        light.direction = nonZeroVec3(
            require(node, "direction", "add \"direction\": [x, y, z], the way the light travels"),
            "direction");
    }
    return light;
}

lighting::Material Loader::readMaterial(const Node& node) const {
    requireObject(node, "a material object, e.g. {\"model\": \"phong\", \"rd\": 0.8}, or the "
                        "name of a material");
    checkKeys(node, materialKeys(), " in a material");
    lighting::Material material;
    material.model = lighting::defaultModel();
    if (has(node, "model")) {
        std::vector<std::pair<std::string, lighting::ModelId>> options;
        const auto all = lighting::models();
        for (std::size_t i = 0; i < all.size(); ++i) {
            options.emplace_back(std::string(all[i].name), static_cast<lighting::ModelId>(i));
        }
        material.model = choice(member(node, "model"), options, "model");
    }
    if (has(node, "shading")) {
        std::vector<std::pair<std::string, lighting::Shading>> options;
        for (lighting::Shading s : lighting::allShadings) {
            options.emplace_back(std::string(lighting::shadingName(s)), s);
        }
        material.shading = choice(member(node, "shading"), options, "shading");
    }
    for (const auto& item : node.value.items()) {
        if (item.key() == "model" || item.key() == "shading") {
            continue;
        }
        const ParamSpec* spec = findParameter(item.key());
        const Node value = member(node, item.key());
        if (spec == nullptr) {
            fail(value, "no lighting model parameter of this name is known to the loader; "
                        "this is a bug in shadelab");
        }
        switch (spec->kind) {
        case K::Color:
            material.*(spec->color) = color(value, spec->min, spec->max);
            break;
        case K::Scalar:
            material.*(spec->scalar) = ranged(value, spec->min, spec->minExclusive, spec->max);
            break;
        case K::Distribution: {
            std::vector<std::pair<std::string, lighting::Distribution>> options{
                {"beckmann", lighting::Distribution::Beckmann},
                {"ggx", lighting::Distribution::Ggx}};
            material.distribution = choice(value, options, "distribution");
            break;
        }
        }
    }
    return material;
}

std::shared_ptr<const geometry::MeshData> Loader::readMesh(const Node& node, std::string& label) {
    const std::vector<std::string> builtins{"sphere", "plane", "cube", "triangle"};
    std::string type;
    geometry::SphereDesc sphere;
    std::filesystem::path file;
    if (node.value.is_object()) {
        if (has(node, "file")) {
            checkKeys(node, {"file"}, " in a file mesh");
            const Node fileNode = member(node, "file");
            const std::string name = string(fileNode);
            if (name.empty()) {
                fail(fileNode, "must not be empty; give the path of an OBJ file");
            }
            file = std::filesystem::path(name);
            if (file.is_relative()) {
                file = base_ / file;
            }
            file = file.lexically_normal();
            std::error_code ec;
            if (!std::filesystem::is_regular_file(file, ec)) {
                fail(fileNode,
                     "mesh file not found: " + file.string() +
                         "; check the path, which is relative to the scene file's folder");
            }
            const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
            const std::string key = "file:" + (ec ? file.string() : canonical.string());
            label = name;
            if (auto it = meshes_.find(key); it != meshes_.end()) {
                return it->second;
            }
            try {
                auto mesh = std::make_shared<const geometry::MeshData>(geometry::loadObj(file));
                meshes_.emplace(key, mesh);
                return mesh;
            } catch (const std::exception& ex) {
                std::string reason = ex.what();
                std::replace(reason.begin(), reason.end(), '\n', ' ');
                fail(fileNode, "cannot load mesh file " + file.string() + ": " + reason +
                                   "; check that it is a valid Wavefront OBJ file");
            }
        }
    } else if (!node.value.is_string()) {
        wrongType(node, "a mesh: a built-in name such as \"sphere\", {\"type\": \"sphere\", "
                        "\"slices\": S, \"stacks\": T} or {\"file\": \"model.obj\"}");
    }
    const Node typeNode =
        node.value.is_string()
            ? node
            : require(node, "type",
                      "add \"type\": \"sphere\" (or plane, cube, triangle), or use the file "
                      "form {\"file\": \"model.obj\"}");
    type = string(typeNode);
    if (std::find(builtins.begin(), builtins.end(), type) == builtins.end()) {
        fail(typeNode, "unknown mesh " + inQuotes(type) + "; " +
                           suggestion(type, builtins, "built-in meshes") +
                           " (or use {\"file\": \"model.obj\"})");
    }
    if (node.value.is_object()) {
        if (type == "sphere") {
            checkKeys(node, {"type", "slices", "stacks"}, " in a sphere mesh");
            if (has(node, "slices")) {
                sphere.slices = static_cast<int>(integer(member(node, "slices"), 3, 4096));
            }
            if (has(node, "stacks")) {
                sphere.stacks = static_cast<int>(integer(member(node, "stacks"), 2, 4096));
            }
        } else {
            checkKeys(node, {"type"}, " (the " + type + " mesh takes no parameters)");
        }
    }
    std::string key = type;
    if (type == "sphere") {
        key = "sphere " + std::to_string(sphere.slices) + "x" + std::to_string(sphere.stacks);
    }
    label = key;
    if (auto it = meshes_.find(key); it != meshes_.end()) {
        return it->second;
    }
    geometry::MeshData data;
    if (type == "sphere") {
        data = geometry::makeSphere(sphere);
    } else if (type == "plane") {
        data = geometry::makePlane();
    } else if (type == "cube") {
        data = geometry::makeCube();
    } else {
        data = geometry::makeTriangle();
    }
    auto mesh = std::make_shared<const geometry::MeshData>(std::move(data));
    meshes_.emplace(key, mesh);
    return mesh;
}

Transform Loader::readTransform(const Node& node) const {
    requireArray(node, "a list of transform steps, e.g. [{\"translate\": [1, 0, 0]}]");
    const std::vector<std::string> stepKeys{"translate", "scale", "rotate", "spin"};
    Transform transform;
    for (std::size_t i = 0; i < node.value.size(); ++i) {
        const Node step = element(node, i);
        requireObject(step, "a transform step: {\"translate\": ...}, {\"scale\": ...}, "
                            "{\"rotate\": ...} or {\"spin\": ...}");
        checkKeys(step, stepKeys, " in a transform step");
        if (step.value.size() != 1) {
            fail(step, "a transform step must have exactly one key (translate, scale, rotate or "
                       "spin), this one has " +
                           std::to_string(step.value.size()) +
                           "; write each step as its own object");
        }
        const std::string kind = step.value.begin().key();
        const Node arg = member(step, kind);
        if (kind == "translate") {
            transform.then<Translate>(vec3(arg));
        } else if (kind == "scale") {
            glm::vec3 factors;
            if (arg.value.is_number()) {
                factors = glm::vec3(toFloat(arg));
                if (factors.x == 0.0f) {
                    fail(arg, "a scale factor must not be 0; use 1 to leave an axis unscaled");
                }
            } else {
                if (!arg.value.is_array() || arg.value.size() != 3) {
                    wrongType(arg, "a number or an array of 3 numbers [sx, sy, sz]");
                }
                for (int c = 0; c < 3; ++c) {
                    const Node f = element(arg, static_cast<std::size_t>(c));
                    factors[c] = toFloat(f);
                    if (factors[c] == 0.0f) {
                        fail(f, "a scale factor must not be 0; use 1 to leave an axis unscaled");
                    }
                }
            }
            transform.then<Scale>(factors);
        } else {
            const bool isSpin = kind == "spin";
            const std::string angleKey = isSpin ? "degreesPerSecond" : "degrees";
            requireObject(arg, "an object {\"axis\": [x, y, z], \"" + angleKey + "\": a}");
            checkKeys(arg, {"axis", angleKey}, " in a " + kind + " step");
            const glm::vec3 axis =
                nonZeroVec3(require(arg, "axis", "add \"axis\": [x, y, z]"), "the axis");
            const float angle =
                toFloat(require(arg, angleKey, "add \"" + angleKey + "\": a number"));
            if (isSpin) {
                transform.then<Spin>(axis, angle);
            } else {
                transform.then<Rotate>(axis, angle);
            }
        }
    }
    return transform;
}

Object Loader::readObject(const Node& node,
                          const std::map<std::string, lighting::Material>& named) {
    requireObject(node, "an object with a \"mesh\" and a \"material\"");
    checkKeys(node, {"name", "mesh", "material", "transform"}, " in an object");
    Object object;
    if (has(node, "name")) {
        object.name = string(member(node, "name"));
    }
    object.mesh =
        readMesh(require(node, "mesh",
                         "add \"mesh\": \"sphere\" (or plane, cube, triangle, a parametric "
                         "or a file form)"),
                 object.meshLabel);
    const Node materialNode =
        require(node, "material", "add \"material\": the name of a material or an inline one");
    if (materialNode.value.is_string()) {
        const std::string name = materialNode.value.get<std::string>();
        const auto it = named.find(name);
        if (it == named.end()) {
            if (named.empty()) {
                fail(materialNode, "unknown material " + inQuotes(name) +
                                       "; the scene defines no named materials: define it in "
                                       "\"materials\" or write the material inline");
            }
            std::vector<std::string> names;
            for (const auto& entry : named) {
                names.push_back(entry.first);
            }
            fail(materialNode, "unknown material " + inQuotes(name) + "; " +
                                   suggestion(name, names, "the named materials"));
        }
        object.material = it->second;
    } else {
        object.material = readMaterial(materialNode);
    }
    if (has(node, "transform")) {
        object.transform = readTransform(member(node, "transform"));
    }
    return object;
}

Scene Loader::run() {
    // Stage 1: parse, recording positions.
    const char* cursor = text_.data();
    DocumentBuilder builder(text_, &cursor);
    CountingIterator first(text_.data(), &cursor);
    CountingIterator last(text_.data() + text_.size(), &cursor);
    json::sax_parse(first, last, &builder);
    if (builder.error) {
        failAt(builder.error->offset, builder.error->path, builder.error->message);
    }
    positions_ = std::move(builder.positions);
    const json document = std::move(builder.document);

    // Stage 2: validate and convert.
    const Node root{document, ""};
    if (!root.value.is_object()) {
        wrongType(root, "a JSON object { ... } at the top level of the scene file");
    }
    readFormat(root);
    checkKeys(root,
              {"format", "name", "size", "background", "colorSpace", "ambient", "camera", "lights",
               "materials", "objects"},
              " at the top level");

    Scene scene;
    scene.name = defaultName();
    if (has(root, "name")) {
        const Node nameNode = member(root, "name");
        scene.name = string(nameNode);
        if (scene.name.empty()) {
            fail(nameNode, "must not be empty; leave \"name\" out to use the file's name");
        }
    }
    if (has(root, "size")) {
        const Node size = member(root, "size");
        if (!size.value.is_array() || size.value.size() != 2) {
            wrongType(size, "an array of 2 integers [width, height]");
        }
        scene.size.width = static_cast<int>(integer(element(size, 0), 1, maxImageDimension));
        scene.size.height = static_cast<int>(integer(element(size, 1), 1, maxImageDimension));
    }
    if (has(root, "background")) {
        scene.background = color(member(root, "background"), 0.0, 1.0);
    }
    if (has(root, "colorSpace")) {
        scene.colorSpace = choice<ColorSpace>(
            member(root, "colorSpace"),
            {{"linear", ColorSpace::Linear}, {"srgb", ColorSpace::Srgb}}, "colour space");
    }
    LightsState lights;
    if (has(root, "ambient")) {
        lights.ambient = color(member(root, "ambient"), 0.0, unbounded);
    }
    readCamera(
        require(root, "camera", "add \"camera\": {\"eye\": [x, y, z], \"target\": [x, y, z]}"),
        scene);
    if (has(root, "lights")) {
        const Node list = member(root, "lights");
        requireArray(list, "a list of lights");
        if (list.value.size() > maxLights) {
            fail(list, "has " + std::to_string(list.value.size()) + " lights, at most " +
                           std::to_string(maxLights) + " are supported; remove some");
        }
        for (std::size_t i = 0; i < list.value.size(); ++i) {
            lights.lights.push_back(readLight(element(list, i)));
        }
    }
    scene.lights.setAll(std::move(lights));
    if (has(root, "materials")) {
        const Node materials = member(root, "materials");
        requireObject(materials,
                      "an object of named materials, e.g. {\"blue\": {\"rd\": [0, 0, 1]}}");
        for (const auto& item : materials.value.items()) {
            scene.materials.emplace(item.key(), readMaterial(member(materials, item.key())));
        }
    }
    const Node objects =
        require(root, "objects", "add \"objects\": [{\"mesh\": \"sphere\", \"material\": ...}]");
    requireArray(objects, "a list of objects");
    if (objects.value.empty()) {
        fail(objects, "must hold at least one object; add {\"mesh\": \"sphere\", \"material\": "
                      "{...}}");
    }
    for (std::size_t i = 0; i < objects.value.size(); ++i) {
        scene.objects.push_back(readObject(element(objects, i), scene.materials));
    }
    return scene;
}

} // namespace

Scene parseScene(std::string_view json, const std::string& fileLabel,
                 const std::filesystem::path& baseDirectory) {
    Loader loader(json, fileLabel, baseDirectory);
    return loader.run();
}

Scene loadSceneFile(const std::filesystem::path& file) {
    const std::string label = file.string();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw SceneError(label + ": cannot read scene file: it is a directory; check the path");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const std::string reason =
            std::filesystem::exists(file, ec) ? "permission denied" : "no such file";
        throw SceneError(label + ": cannot read scene file: " + reason + "; check the path");
    }
    std::ostringstream contents;
    contents << in.rdbuf();
    if (in.bad()) {
        throw SceneError(label + ": cannot read scene file: read error; check the path");
    }
    Scene scene = parseScene(contents.str(), label, file.parent_path());
    scene.sourceFile = file;
    return scene;
}

Scene loadScene(const std::string& pathOrName) {
    std::error_code ec;
    const std::filesystem::path path(pathOrName);
    if (std::filesystem::exists(path, ec) || path.extension() == ".json") {
        return loadSceneFile(path);
    }
    for (const BuiltinScene& builtin : builtinScenes()) {
        if (builtin.name == pathOrName) {
            return loadBuiltinScene(pathOrName);
        }
    }
    std::vector<std::string> names;
    for (const BuiltinScene& builtin : builtinScenes()) {
        names.emplace_back(builtin.name);
    }
    throw SceneError(pathOrName + ": neither a scene file nor a built-in scene; " +
                     suggestion(pathOrName, names, "the built-in scenes") +
                     " (or give the path of a .json file)");
}

} // namespace shadelab::scene
