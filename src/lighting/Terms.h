// SPDX-License-Identifier: MIT
#pragma once
// Term views (docs/lighting.md, "Term views"): which part of C a picture shows. C is
// ambient + diffuse + specular + emissive, each model naming which of its parts is which
// (the table in docs/lighting.md), so the four views sum, before the clamp, to `all`.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::lighting {

enum class Term : std::uint8_t { All, Ambient, Diffuse, Specular, Emissive };
inline constexpr Term allTerms[] = {Term::All, Term::Ambient, Term::Diffuse, Term::Specular,
                                    Term::Emissive};

// Whether a picture of `shown` draws the part `part` (never All).
constexpr bool drawsTerm(Term shown, Term part) {
    return shown == Term::All || shown == part;
}

std::string_view termName(Term term);
// Their names in the enum's order, for the command line, the viewer's menu and the page.
std::vector<std::string> termNames();
std::optional<Term> findTerm(std::string_view name);
// The #define the shader composer emits for a term view (shaders/models.glsl); empty for All,
// whose programs are exactly those without term views.
std::string termDefines(Term term);

} // namespace shadelab::lighting
