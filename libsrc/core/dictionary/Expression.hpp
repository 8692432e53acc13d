#pragma once
// The arithmetic behind #calc: + - * / ^, unary minus, parentheses, sqrt sin cos tan asin acos atan
// exp log log10 pow(a,b) atan2(a,b) abs min max floor ceil round, the constant pi, and $variables.
// "$a/b" is a scoped look-up of b in a, so a division needs spaces: "$a / $b".
#include <functional>
#include <string>

namespace op {

// `variable` returns the value of $name (name without '$', braces removed). Errors throw InputError
// whose message starts with `context` (e.g. "system/x:3: key 'a': ").
double evaluateExpression(const std::string& expression, const std::function<double(const std::string&)>& variable,
                          const std::string& context);

}  // namespace op
