#pragma once
#include <exception>
#include <iostream>
#include <new>

#include "core/Error.hpp"

namespace op {

// Calls body(); a FatalError (bad input, divergence) prints its message and returns 1; anything else is a bug and
// is reported as such, still without a C++ type name for the user to decode.
template <class F>
int runGuarded(F&& body) {
    try {
        return body();
    } catch (const FatalError& e) {
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: " << e.what() << "\n\nExiting.\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: out of memory\n\nExiting.\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR (internal, please report): " << e.what() << "\n\nExiting.\n";
        return 2;
    }
}

}  // namespace op
