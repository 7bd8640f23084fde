#include "spec/bool_expr.hpp"

#include <cctype>
#include <stdexcept>

namespace forager::spec {
namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '@' || c == '-'; }

// Recursive descent: or := and ('||' and)*; and := unary ('&&' unary)*;
// unary := '!' unary | '(' or ')' | word.
class Parser {
public:
    explicit Parser(std::string_view t) : t_(t) {}
    BoolExpr whole() {
        BoolExpr e = disjunction();
        skip();
        if (at_ != t_.size()) fail("an operator or the end");
        return e;
    }

private:
    std::string_view t_;
    std::size_t at_ = 0;

    [[noreturn]] void fail(const char* expected) const {
        throw std::invalid_argument("expression '" + std::string(t_) + "', column " + std::to_string(at_ + 1) + ": expected " + expected);
    }
    void skip() {
        while (at_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[at_]))) ++at_;
    }
    bool eat(std::string_view op) {
        skip();
        if (t_.substr(at_, op.size()) != op) return false;
        at_ += op.size();
        return true;
    }
    static BoolExpr join(BoolExpr::Op op, std::vector<BoolExpr> kids) {
        if (kids.size() == 1) return std::move(kids[0]);
        BoolExpr e;
        e.op = op;
        e.kids = std::move(kids);
        return e;
    }
    BoolExpr disjunction() {
        std::vector<BoolExpr> kids{conjunction()};
        while (eat("||")) kids.push_back(conjunction());
        return join(BoolExpr::Op::disjunction, std::move(kids));
    }
    BoolExpr conjunction() {
        std::vector<BoolExpr> kids{unary()};
        while (eat("&&")) kids.push_back(unary());
        return join(BoolExpr::Op::conjunction, std::move(kids));
    }
    BoolExpr unary() {
        if (eat("!")) {
            BoolExpr e;
            e.op = BoolExpr::Op::negation;
            e.kids.push_back(unary());
            return e;
        }
        if (eat("(")) {
            BoolExpr e = disjunction();
            if (!eat(")")) fail("')'");
            return e;
        }
        skip();
        const std::size_t from = at_;
        while (at_ < t_.size() && word_char(t_[at_])) ++at_;
        if (at_ == from) fail("a name, '!' or '('");
        BoolExpr e;
        const std::string_view w = t_.substr(from, at_ - from);
        if (w == "true" || w == "false") {
            e.op = BoolExpr::Op::constant;
            e.value = w == "true";
        } else {
            e.op = BoolExpr::Op::atom;
            e.atom = std::string(w);
        }
        return e;
    }
};

// Binding strength, as guard_expr.hpp prints: or 1, and 2, not 3, atom 4.
using Rename = std::function<std::string(const std::string&)>;
void print_to(std::string& out, const BoolExpr& e, int ctx, const Rename& atom) {
    switch (e.op) {
    case BoolExpr::Op::atom: out += atom ? atom(e.atom) : e.atom; return;
    case BoolExpr::Op::constant: out += e.value ? "true" : "false"; return;
    case BoolExpr::Op::negation:
        if (ctx > 3) out += '(';
        out += '!';
        print_to(out, e.kids[0], 4, atom);
        if (ctx > 3) out += ')';
        return;
    case BoolExpr::Op::conjunction:
    case BoolExpr::Op::disjunction: {
        const bool conj = e.op == BoolExpr::Op::conjunction;
        const int prec = conj ? 2 : 1;
        if (ctx > prec) out += '(';
        for (std::size_t i = 0; i < e.kids.size(); ++i) {
            if (i) out += conj ? " && " : " || ";
            print_to(out, e.kids[i], conj ? 2 : 3, atom); // a conjunction inside a disjunction gets parentheses
        }
        if (ctx > prec) out += ')';
        return;
    }
    }
}

void atoms_to(std::vector<std::string>& out, const BoolExpr& e) {
    if (e.op == BoolExpr::Op::atom) out.push_back(e.atom);
    for (const auto& k : e.kids) atoms_to(out, k);
}

} // namespace

BoolExpr parse_bool_expr(std::string_view text) { return Parser(text).whole(); }

std::string print(const BoolExpr& e) {
    std::string s;
    print_to(s, e, 0, nullptr);
    return s;
}

std::string print(const BoolExpr& e, const std::function<std::string(const std::string&)>& atom) {
    std::string s;
    print_to(s, e, 0, atom);
    return s;
}

std::vector<std::string> atoms(const BoolExpr& e) {
    std::vector<std::string> out;
    atoms_to(out, e);
    return out;
}

} // namespace forager::spec
