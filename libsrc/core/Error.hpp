#pragma once
// Errors the user sees. Applications catch FatalError in main, print its message and exit non-zero,
// so no C++ function names ever reach the user.
#include <stdexcept>
#include <string>

namespace op {

// Any error that ends a run (bad input, a diverging run, a missing file).
class FatalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad user input; the message already names file, line and key.
class InputError : public FatalError {
public:
    using FatalError::FatalError;
};

}  // namespace op
