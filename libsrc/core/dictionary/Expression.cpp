#include "core/dictionary/Expression.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/Error.hpp"

namespace op {

namespace {

// Recursive-descent evaluator over the expression text; depth is bounded so hostile input cannot
// overflow the stack.
class Evaluator {
public:
    Evaluator(const std::string& s, const std::function<double(const std::string&)>& var, const std::string& context)
        : s_(s), var_(var), context_(context) {}

    double run() {
        double v = expression();
        skipSpace();
        if (i_ < s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
        if (!std::isfinite(v)) fail("the result is not a finite number");
        return v;
    }

private:
    const std::string& s_;
    const std::function<double(const std::string&)>& var_;
    const std::string& context_;
    std::size_t i_ = 0;
    int depth_ = 0;

    [[noreturn]] void fail(const std::string& why) const {
        throw InputError(context_ + "#calc \"" + s_ + "\": " + why + " (at character " + std::to_string(i_ + 1) + ")");
    }

    void skipSpace() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    bool accept(char c) {
        skipSpace();
        if (i_ < s_.size() && s_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!accept(c)) fail(std::string("expected '") + c + "'");
    }

    struct DepthGuard {
        Evaluator& e;
        explicit DepthGuard(Evaluator& ev) : e(ev) {
            if (++e.depth_ > 200) e.fail("expression nested too deeply");
        }
        ~DepthGuard() { --e.depth_; }
    };

    double expression() {
        DepthGuard guard(*this);
        double v = term();
        while (true) {
            if (accept('+'))
                v += term();
            else if (accept('-'))
                v -= term();
            else
                return v;
        }
    }

    double term() {
        double v = unary();
        while (true) {
            if (accept('*'))
                v *= unary();
            else if (accept('/'))
                v /= unary();
            else
                return v;
        }
    }

    double unary() {
        DepthGuard guard(*this);
        if (accept('-')) return -unary();
        if (accept('+')) return unary();
        return power();
    }

    double power() {
        double base = primary();
        if (accept('^')) return std::pow(base, unary());  // right associative, binds tighter than unary minus
        return base;
    }

    double number() {
        std::size_t begin = i_;
        while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            std::size_t k = i_ + 1;
            if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
            if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
                i_ = k;
                while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
            }
        }
        double v = 0;
        auto [p, ec] = std::from_chars(s_.data() + begin, s_.data() + i_, v);
        if (ec != std::errc() || p != s_.data() + i_) {
            i_ = begin;
            fail("malformed number");
        }
        return v;
    }

    std::string variableName() {
        ++i_;  // '$'
        std::string name;
        if (i_ < s_.size() && s_[i_] == '{') {
            std::size_t end = s_.find('}', i_);
            if (end == std::string::npos) fail("unterminated '${'");
            name = s_.substr(i_ + 1, end - i_ - 1);
            i_ = end + 1;
        } else {
            while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                                      s_[i_] == '.' || s_[i_] == '/' || s_[i_] == '!' || s_[i_] == ':'))
                name += s_[i_++];
        }
        if (name.empty()) fail("'$' must be followed by a variable name");
        return name;
    }

    double call(const std::string& f, const std::vector<double>& a) {
        auto need = [&](std::size_t n) {
            if (a.size() != n)
                fail(f + "() takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + ", given " +
                     std::to_string(a.size()));
        };
        using F1 = double (*)(double);
        static const std::pair<const char*, F1> unaryFunctions[] = {
            {"sqrt", [](double x) { return std::sqrt(x); }},   {"sin", [](double x) { return std::sin(x); }},
            {"cos", [](double x) { return std::cos(x); }},     {"tan", [](double x) { return std::tan(x); }},
            {"asin", [](double x) { return std::asin(x); }},   {"acos", [](double x) { return std::acos(x); }},
            {"atan", [](double x) { return std::atan(x); }},   {"exp", [](double x) { return std::exp(x); }},
            {"log", [](double x) { return std::log(x); }},     {"log10", [](double x) { return std::log10(x); }},
            {"abs", [](double x) { return std::abs(x); }},     {"mag", [](double x) { return std::abs(x); }},
            {"floor", [](double x) { return std::floor(x); }}, {"ceil", [](double x) { return std::ceil(x); }},
            {"round", [](double x) { return std::round(x); }}, {"sinh", [](double x) { return std::sinh(x); }},
            {"cosh", [](double x) { return std::cosh(x); }},   {"tanh", [](double x) { return std::tanh(x); }},
        };
        for (const auto& [name, fn] : unaryFunctions) {
            if (f == name) {
                need(1);
                return fn(a[0]);
            }
        }
        if (f == "pow") return need(2), std::pow(a[0], a[1]);
        if (f == "atan2") return need(2), std::atan2(a[0], a[1]);
        if (f == "min" || f == "max") {
            if (a.empty()) fail(f + "() needs at least one argument");
            double v = a[0];
            for (double x : a) v = (f == "min") ? std::min(v, x) : std::max(v, x);
            return v;
        }
        fail("unknown function '" + f + "'");
    }

    double primary() {
        skipSpace();
        if (i_ >= s_.size()) fail("unexpected end of expression");
        char c = s_[i_];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
        if (c == '(') {
            ++i_;
            double v = expression();
            expect(')');
            return v;
        }
        if (c == '$') return var_(variableName());
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::string name;
            while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
                name += s_[i_++];
            if (accept('(')) {
                std::vector<double> args;
                if (!accept(')')) {
                    do args.push_back(expression());
                    while (accept(','));
                    expect(')');
                }
                return call(name, args);
            }
            if (name == "pi") return std::numbers::pi;
            fail("unknown name '" + name + "' (variables are written $name)");
        }
        fail("unexpected '" + std::string(1, c) + "'");
    }
};

}  // namespace

double evaluateExpression(const std::string& expression, const std::function<double(const std::string&)>& variable,
                          const std::string& context) {
    return Evaluator(expression, variable, context).run();
}

}  // namespace op
