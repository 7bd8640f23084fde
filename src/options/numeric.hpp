#pragma once
// Numeric command-line options, checked alike by forager and forager-ev3: the
// whole text must be a finite number (CLI11's own number checks let "nan" and
// "inf" through) inside the option's range. A refusal names the value and the
// range; CLI11 puts the option's name in front ("--duration: 'nan' is not ...").
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace forager::options {

// [lo, hi], or (lo, hi] when lo itself is refused (durations, rates).
struct Interval {
    double lo;            // the smallest value allowed, or the bound just below it when lo_open
    double hi;            // the largest value allowed
    bool lo_open = false; // lo itself is out: (0, hi] for "more than zero"
};

// The whole of `text` as a finite number; nothing for "", "5s", "nan", "inf" or an overflow.
std::optional<double> parse_finite(const std::string& text);

// "" if `text` is a number in `range`, else what is wrong with it:
// "'nan' is not a number of seconds in (0, 10000000]". `unit` may be "".
std::string check_number(const std::string& text, const Interval& range, const char* unit);

// "" if `text` is a whole number in [lo, hi] (decimal digits, an optional minus), else what is wrong.
std::string check_integer(const std::string& text, long long lo, long long hi);

// "" if `text` is a seed: a whole number in [0, 2^64 - 1], decimal digits only.
std::string check_seed(const std::string& text);

// The halves of "A<sep>B", each passing `check` (a check_... above); otherwise throws
// CLI::ValidationError naming `option`, the text, the expected `form` ("A-B") and what is wrong.
std::pair<std::string, std::string> read_pair(const std::string& option, const std::string& text, char sep,
                                              const std::function<std::string(const std::string&)>& check,
                                              const char* form);

// "A-B" or "I/N" (the `form`): two whole numbers in [lo, hi], the first at most
// the second (`order` says so: "A <= B"), or a CLI::ValidationError naming the
// option and what is wrong.
std::pair<long long, long long> ordered_pair(const char* option, const std::string& text, char sep, long long lo, long long hi,
                                             const char* form, const char* order);

// The three checks as CLI11 validators, for add_option(...)->check(...).
CLI::Validator number_in(const Interval& range, const char* unit = "");
CLI::Validator integer_in(long long lo, long long hi);
CLI::Validator seed();

} // namespace forager::options
