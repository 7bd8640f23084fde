#include "options/numeric.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace forager::options {
namespace {
// 15 significant digits: 10000000, not 1e+07; 0.001, not 0.0010000.
std::string show(double v) {
    std::ostringstream o;
    o.precision(15);
    o << v;
    return o.str();
}

std::string show(const Interval& r) {
    return (r.lo_open ? "(" : "[") + show(r.lo) + ", " + show(r.hi) + "]";
}

bool inside(double v, const Interval& r) { return (r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi; }

// Decimal digits, after one leading minus when `sign` allows it.
bool all_digits(const std::string& text, bool sign) {
    const std::size_t first = sign && !text.empty() && text[0] == '-' ? 1 : 0;
    if (text.size() == first) return false;
    for (std::size_t i = first; i < text.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(text[i]))) return false;
    return true;
}

// Splits "A<sep>B" at the first `sep` after A's first character, so A may be "-1"; nothing without one.
std::optional<std::pair<std::string, std::string>> split_pair(const std::string& text, char sep) {
    const std::size_t at = text.find(sep, 1);
    if (at == std::string::npos) return std::nullopt;
    return std::make_pair(text.substr(0, at), text.substr(at + 1));
}

CLI::Validator validator(std::function<std::string(const std::string&)> check, std::string description) {
    return CLI::Validator([check = std::move(check)](std::string& text) { return check(text); }, std::move(description));
}
} // namespace

std::optional<double> parse_finite(const std::string& text) {
    // strtod would skip leading blanks; CLI11 converts the text as it stands.
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string check_number(const std::string& text, const Interval& range, const char* unit) {
    const std::optional<double> v = parse_finite(text);
    if (v && inside(*v, range)) return "";
    return "'" + text + "' is not a number" + (*unit ? std::string(" of ") + unit : "") + " in " + show(range);
}

std::string check_integer(const std::string& text, long long lo, long long hi) {
    if (all_digits(text, true)) {
        errno = 0;
        const long long v = std::strtoll(text.c_str(), nullptr, 10);
        if (errno == 0 && v >= lo && v <= hi) return "";
    }
    return "'" + text + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string check_seed(const std::string& text) {
    if (all_digits(text, false)) {
        errno = 0;
        std::strtoull(text.c_str(), nullptr, 10);
        if (errno == 0) return "";
    }
    return "'" + text + "' is not a seed (an integer in [0, " +
           std::to_string(std::numeric_limits<unsigned long long>::max()) + "])";
}

std::pair<std::string, std::string> read_pair(const std::string& option, const std::string& text, char sep,
                                              const std::function<std::string(const std::string&)>& check,
                                              const char* form) {
    const auto halves = split_pair(text, sep);
    if (!halves) throw CLI::ValidationError(option, "'" + text + "' is not " + form);
    for (const std::string* half : {&halves->first, &halves->second})
        if (std::string why = check(*half); !why.empty())
            throw CLI::ValidationError(option, "'" + text + "' is not " + form + ": " + why);
    return *halves;
}

CLI::Validator number_in(const Interval& range, const char* unit) {
    return validator([range, unit](const std::string& text) { return check_number(text, range, unit); },
                     "in " + show(range));
}

CLI::Validator integer_in(long long lo, long long hi) {
    return validator([lo, hi](const std::string& text) { return check_integer(text, lo, hi); },
                     "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

CLI::Validator seed() {
    return validator([](const std::string& text) { return check_seed(text); }, "");
}

std::pair<long long, long long> ordered_pair(const char* option, const std::string& text, char sep, long long lo, long long hi,
                                             const char* form, const char* order) {
    const auto check = [lo, hi](const std::string& s) { return check_integer(s, lo, hi); };
    const auto [a, b] = read_pair(option, text, sep, check, form);
    const long long first = std::stoll(a), second = std::stoll(b);
    if (first > second) throw CLI::ValidationError(option, "'" + text + "' is not " + form + " with " + order);
    return {first, second};
}

} // namespace forager::options
