#pragma once
// Splits dictionary text into tokens following OpenFOAM's lexical rules: // and /* */ comments,
// words with balanced parentheses (div(phi,U)), "strings", numbers, punctuation, $variables,
// #directives and #{ verbatim #} blocks.
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary/Token.hpp"

namespace op {

// Throws InputError "file:line: message" at the first lexical error.
std::vector<Token> tokenize(const std::string& text, const std::shared_ptr<const std::string>& file);

// Stops at the first lexical error and appends a Token::Kind::error token holding the message, so
// that the parser can report it together with the key being read.
std::vector<Token> tokenizeKeepingErrors(const std::string& text, const std::shared_ptr<const std::string>& file);

// Is the whole text a number in dictionary syntax (no hex, no inf/nan)? Fills the token's number fields.
bool classifyNumber(Token& token);

}  // namespace op
