#include "smc/query.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/mission.hpp"

namespace forager::smc {
namespace {

// A left-to-right reader of the query text that names the column of a fault.
class Reader {
public:
    explicit Reader(const std::string& text) : text_(text) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw QueryError("query '" + text_ + "': column " + std::to_string(pos_ + 1) + ": " + what);
    }
    void skip_space() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool at_end() {
        skip_space();
        return pos_ >= text_.size();
    }
    bool take(const std::string& token) {
        skip_space();
        if (text_.compare(pos_, token.size(), token) != 0) return false;
        pos_ += token.size();
        return true;
    }
    void expect(const std::string& token, const std::string& what) {
        if (!take(token)) fail("expected " + what);
    }
    double number(const std::string& what) {
        skip_space();
        const char* begin = text_.c_str() + pos_;
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(v)) fail("expected " + what);
        pos_ += static_cast<std::size_t>(end - begin);
        return v;
    }
    std::string word() { // an atom: letters, digits, '_', '-', '>', '='
        skip_space();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || std::string("_->=").find(text_[pos_]) != std::string::npos))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    std::size_t pos() const { return pos_; }
    void seek(std::size_t p) { pos_ = p; }

private:
    const std::string& text_;
    std::size_t pos_ = 0;
};

std::string event_list() {
    std::string s;
    for (const auto& k : sim::failure_kinds()) s += std::string(k.kind) + ", ";
    return s + "all_home, home>=K";
}

std::string property_list() {
    std::string s;
    for (const auto& p : sim::property_names()) s += (s.empty() ? "" : ", ") + p;
    return s + ", !EVENT";
}

// EVENT: a failure kind, all_home or home>=K. Sets q.event and q.property.
bool read_event(const std::string& w, Query& q) {
    for (const auto& k : sim::failure_kinds())
        if (w == k.kind) {
            q.event = w;
            q.property = k.property ? k.property : "";
            return true;
        }
    if (w == "all_home") {
        q.event = w;
        return true;
    }
    if (w.rfind("home>=", 0) == 0) {
        char* end = nullptr;
        const long k = std::strtol(w.c_str() + 6, &end, 10);
        if (w.size() > 6 && *end == '\0' && k >= 1 && k <= 1000) {
            q.event = w;
            q.home_at_least = static_cast<int>(k);
            return true;
        }
    }
    return false;
}

// The event a property's failure is ("inside" -> escaped).
bool read_property(const std::string& w, Query& q) {
    for (const auto& k : sim::failure_kinds())
        if (k.property && w == k.property) {
            q.event = k.kind;
            q.property = k.property;
            return true;
        }
    return false;
}

void read_path(Reader& r, Query& q) {
    if (r.take("<>")) {
        q.always = false;
        r.skip_space();
        const std::size_t at = r.pos();
        const std::string w = r.word();
        if (read_event(w, q)) return;
        r.seek(at);
        if (read_property(w, q)) r.fail("'<> " + w + "' holds at time 0 in every mission: did you mean '[] " + w + "' or '<> " + q.event + "'?");
        r.fail("unknown event '" + w + "' (events: " + event_list() + ")");
    }
    if (r.take("[]")) {
        q.always = true;
        const bool negated = r.take("!");
        r.skip_space();
        const std::size_t at = r.pos();
        const std::string w = r.word();
        if (negated ? read_event(w, q) : read_property(w, q)) return;
        r.seek(at);
        Query probe;
        if (!negated && read_event(w, probe)) r.fail("'[] " + w + "' asks that " + w + " holds from time 0: did you mean '[] !" + w + "'?");
        r.fail("unknown property '" + w + "' (properties: " + property_list() + ")");
    }
    r.fail("expected '<>' or '[]'");
}
} // namespace

Query parse_query(const std::string& text) {
    Query q;
    q.text = text;
    Reader r(text);
    r.expect("Pr", "'Pr'");
    r.expect("[", "'[' after Pr");
    r.expect("<=", "'<=' (a time bound: Pr[<=T])");
    r.skip_space();
    const std::size_t horizon_at = r.pos();
    q.horizon_s = r.number("a time bound in seconds");
    if (!(q.horizon_s > 0 && q.horizon_s <= 1e7)) {
        r.seek(horizon_at);
        r.fail("the time bound must be in (0, 1e7] seconds");
    }
    r.expect("]", "']'");
    r.expect("(", "'(' before the path formula");
    read_path(r, q);
    r.expect(")", "')' after the path formula");
    if (r.at_end()) return q;
    if (r.take("<=")) q.bound = Bound::AtMost;
    else if (r.take(">=")) q.bound = Bound::AtLeast;
    else r.fail("expected '<= THETA', '>= THETA' or the end");
    r.skip_space();
    const std::size_t theta_at = r.pos();
    q.theta = r.number("a probability");
    if (!(q.theta > 0 && q.theta < 1)) {
        r.seek(theta_at);
        r.fail("the probability must lie strictly between 0 and 1");
    }
    if (!r.at_end()) r.fail("unexpected text after the probability");
    return q;
}

namespace {
bool event_happened(const Query& q, const nlohmann::json& record) {
    if (q.event == "all_home") return record.at("delivered").get<int>() >= record.at("objects").get<int>();
    if (q.home_at_least > 0) return record.at("delivered").get<int>() >= q.home_at_least;
    for (const auto& f : record.at("failures"))
        if (f.at("kind").get<std::string>() == q.event) return true;
    return false;
}
} // namespace

bool path_holds(const Query& q, const nlohmann::json& record) {
    return event_happened(q, record) != q.always;
}

double event_margin(const Query& q, const nlohmann::json& record) {
    if (q.property.empty()) throw std::invalid_argument("the event '" + q.event + "' has no monitor margin");
    return record.at("margins").at(q.property).get<double>();
}

std::string format_query(const Query& q) {
    std::ostringstream o;
    o << "Pr[<=" << q.horizon_s << "](" << (q.always ? "[] " : "<> ");
    if (q.always) o << (q.property.empty() ? "!" + q.event : q.property);
    else o << q.event;
    o << ")";
    if (q.bound != Bound::None) o << (q.bound == Bound::AtMost ? " <= " : " >= ") << q.theta;
    return o.str();
}

} // namespace forager::smc
