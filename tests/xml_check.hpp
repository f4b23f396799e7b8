#pragma once
// A small checker of XML well-formedness, enough for the SVG that plot/ writes: one root
// element, tags that nest and close, attribute values in quotes, and text and attribute values
// free of a raw '<' or an '&' that starts no entity. Returns the first problem, or "" when the
// document is well-formed.

#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace rookie::testing {

inline std::string xml_problem(std::string_view doc) {
    std::vector<std::string> open;
    std::size_t i = 0;
    int roots = 0;
    auto entity_ok = [&](std::size_t at) {
        for (std::string_view e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
            if (doc.substr(at, e.size()) == e) return true;
        return false;
    };
    auto name_char = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
               c == '.';
    };
    while (i < doc.size()) {
        if (doc[i] == '&') {
            if (!entity_ok(i)) return "a bare '&' in text at " + std::to_string(i);
            ++i;
            continue;
        }
        if (doc[i] == '>') return "a stray '>' at " + std::to_string(i);
        if (doc[i] != '<') {
            if (open.empty() && !std::isspace(static_cast<unsigned char>(doc[i])))
                return "text outside the root element at " + std::to_string(i);
            ++i;
            continue;
        }
        const bool closing = i + 1 < doc.size() && doc[i + 1] == '/';
        std::size_t j = i + (closing ? 2 : 1);
        const std::size_t name_start = j;
        while (j < doc.size() && name_char(doc[j])) ++j;
        const std::string name(doc.substr(name_start, j - name_start));
        if (name.empty()) return "a tag without a name at " + std::to_string(i);
        if (closing) {
            while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
            if (j >= doc.size() || doc[j] != '>') return "an unfinished closing tag " + name;
            if (open.empty() || open.back() != name) return "</" + name + "> closes nothing open";
            open.pop_back();
            i = j + 1;
            continue;
        }
        // Attributes: name="value" or name='value'.
        for (;;) {
            while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
            if (j >= doc.size()) return "an unfinished tag " + name;
            if (doc[j] == '>' || (doc[j] == '/' && j + 1 < doc.size() && doc[j + 1] == '>')) break;
            const std::size_t a = j;
            while (j < doc.size() && name_char(doc[j])) ++j;
            if (a == j) return "a bad attribute in <" + name + ">";
            if (j >= doc.size() || doc[j] != '=')
                return "an attribute without a value in <" + name + ">";
            ++j;
            if (j >= doc.size() || (doc[j] != '"' && doc[j] != '\''))
                return "an unquoted value in <" + name + ">";
            const char q = doc[j++];
            const std::size_t end = doc.find(q, j);
            if (end == std::string_view::npos) return "an unterminated value in <" + name + ">";
            for (std::size_t k = j; k < end; ++k) {
                if (doc[k] == '<') return "a '<' in an attribute of <" + name + ">";
                if (doc[k] == '&' && !entity_ok(k))
                    return "a bare '&' in an attribute of <" + name + ">";
            }
            j = end + 1;
        }
        const bool empty = doc[j] == '/';
        if (open.empty() && ++roots > 1) return "a second root element <" + name + ">";
        if (!empty) open.push_back(name);
        i = j + (empty ? 2 : 1);
    }
    if (!open.empty()) return "<" + open.back() + "> is never closed";
    if (roots != 1) return "no root element";
    return "";
}

}  // namespace rookie::testing
