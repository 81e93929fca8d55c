// SPDX-License-Identifier: MIT
#include "XmlCheck.h"

#include <cctype>
#include <vector>

namespace shadelab::testing {
namespace {

bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || static_cast<unsigned char>(c) >= 0x80;
}

class Parser {
public:
    explicit Parser(std::string_view xml) : s_(xml) {}

    std::string run() {
        skipSpace();
        if (s_.substr(i_, 5) == "<?xml") {
            const auto end = s_.find("?>", i_);
            if (end == std::string_view::npos) {
                return fail("unterminated XML declaration");
            }
            i_ = end + 2;
        }
        int roots = 0;
        std::vector<std::string> open;
        while (i_ < s_.size()) {
            if (s_[i_] != '<') {
                if (open.empty()) {
                    if (!std::isspace(static_cast<unsigned char>(s_[i_]))) {
                        return fail("text outside the root element");
                    }
                    ++i_;
                    continue;
                }
                if (const std::string e = text(); !e.empty()) {
                    return e;
                }
                continue;
            }
            if (s_.substr(i_, 4) == "<!--") {
                const auto end = s_.find("-->", i_);
                if (end == std::string_view::npos) {
                    return fail("unterminated comment");
                }
                i_ = end + 3;
                continue;
            }
            if (s_.substr(i_, 2) == "</") {
                i_ += 2;
                const std::string name = readName();
                skipSpace();
                if (open.empty() || name != open.back()) {
                    return fail("end tag </" + name + "> does not match " +
                                (open.empty() ? std::string("anything") : "<" + open.back() + ">"));
                }
                if (i_ >= s_.size() || s_[i_] != '>') {
                    return fail("end tag not closed");
                }
                ++i_;
                open.pop_back();
                continue;
            }
            ++i_;
            const std::string name = readName();
            if (name.empty()) {
                return fail("a tag without a name");
            }
            if (open.empty() && ++roots > 1) {
                return fail("more than one root element");
            }
            bool selfClosing = false;
            for (;;) {
                skipSpace();
                if (i_ >= s_.size()) {
                    return fail("unterminated tag <" + name + ">");
                }
                if (s_[i_] == '>') {
                    ++i_;
                    break;
                }
                if (s_.substr(i_, 2) == "/>") {
                    i_ += 2;
                    selfClosing = true;
                    break;
                }
                const std::string attribute = readName();
                if (attribute.empty()) {
                    return fail("bad character in tag <" + name + ">");
                }
                skipSpace();
                if (i_ >= s_.size() || s_[i_] != '=') {
                    return fail("attribute " + attribute + " has no value");
                }
                ++i_;
                skipSpace();
                if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) {
                    return fail("attribute " + attribute + " is not quoted");
                }
                const char quote = s_[i_++];
                while (i_ < s_.size() && s_[i_] != quote) {
                    if (s_[i_] == '<') {
                        return fail("'<' inside attribute " + attribute);
                    }
                    if (s_[i_] == '&') {
                        if (const std::string e = entity(); !e.empty()) {
                            return e;
                        }
                        continue;
                    }
                    ++i_;
                }
                if (i_ >= s_.size()) {
                    return fail("unterminated attribute " + attribute);
                }
                ++i_;
            }
            if (!selfClosing) {
                open.push_back(name);
            }
        }
        if (!open.empty()) {
            return fail("<" + open.back() + "> is never closed");
        }
        return roots == 1 ? "" : fail("no root element");
    }

private:
    std::string fail(const std::string& what) const {
        return what + " at byte " + std::to_string(i_);
    }
    void skipSpace() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) {
            ++i_;
        }
    }
    std::string readName() {
        const std::size_t start = i_;
        while (i_ < s_.size() && isNameChar(s_[i_])) {
            ++i_;
        }
        return std::string(s_.substr(start, i_ - start));
    }
    std::string entity() {
        const auto end = s_.find(';', i_);
        if (end == std::string_view::npos || end - i_ > 10) {
            return fail("a bare '&'");
        }
        const std::string_view name = s_.substr(i_ + 1, end - i_ - 1);
        const bool known = name == "amp" || name == "lt" || name == "gt" || name == "quot" ||
                           name == "apos" || (name.size() > 1 && name[0] == '#');
        if (!known) {
            return fail("unknown entity &" + std::string(name) + ";");
        }
        i_ = end + 1;
        return "";
    }
    std::string text() {
        while (i_ < s_.size() && s_[i_] != '<') {
            if (s_[i_] == '&') {
                if (const std::string e = entity(); !e.empty()) {
                    return e;
                }
                continue;
            }
            if (s_[i_] == '>') {
                // Allowed by XML, but our writers always escape it; seeing one means a bug.
                return fail("an unescaped '>' in text");
            }
            ++i_;
        }
        return "";
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

} // namespace

std::string xmlProblem(std::string_view xml) {
    return Parser(xml).run();
}

} // namespace shadelab::testing
