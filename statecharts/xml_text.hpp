#pragma once
// Text inside XML and HTML (SCXML conditions, the replay page's labels), in
// double-quoted attributes or between tags: the four characters markup reads
// as its own there (an apostrophe is safe, no attribute is single-quoted).
#include <string>

namespace forager {

inline std::string xml_escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

} // namespace forager
