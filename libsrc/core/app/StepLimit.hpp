#pragma once
// -steps N, for every solver: run N time steps and stop, the time folders controlDict asks for within them written
// (a check that a case steps, or a run in pieces).
#include <optional>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "core/app/CommandLine.hpp"

namespace op {

// The option, for a main to declare before parsing.
inline void addTimeLoopOptions(CommandLine& cmd) {
    cmd.addOption("steps", "N",
                  "run N time steps and stop (the time folders controlDict's write times ask for within them are "
                  "written): a check that a case steps, or a run in pieces");
}

// -steps N: 0 when not given; InputError for anything but a positive whole number.
inline long stepLimit(const CommandLine& cmd) {
    const std::optional<std::string> v = cmd.option("steps");
    if (!v) return 0;
    std::size_t used = 0;
    long n = 0;
    try {
        n = std::stol(*v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != v->size() || n <= 0)
        throw InputError("-steps: expected a positive whole number of steps, got '" + *v + "'");
    return n;
}

}  // namespace op
