// SPDX-License-Identifier: MIT
#include "lighting/Terms.h"

namespace shadelab::lighting {

std::string_view termName(Term term) {
    switch (term) {
    case Term::Ambient:
        return "ambient";
    case Term::Diffuse:
        return "diffuse";
    case Term::Specular:
        return "specular";
    case Term::Emissive:
        return "emissive";
    case Term::All:
        break;
    }
    return "all";
}

std::vector<std::string> termNames() {
    std::vector<std::string> names;
    for (const Term t : allTerms) {
        names.emplace_back(termName(t));
    }
    return names;
}

std::optional<Term> findTerm(std::string_view name) {
    for (const Term t : allTerms) {
        if (termName(t) == name) {
            return t;
        }
    }
    return std::nullopt;
}

std::string termDefines(Term term) {
    if (term == Term::All) {
        return {};
    }
    std::string name(termName(term));
    for (char& c : name) {
        c = static_cast<char>(c - 'a' + 'A');
    }
    return "#define TERM_VIEW\n#define TERM_" + name + "\n";
}

} // namespace shadelab::lighting
