#pragma once
// The command line every application shares: -case DIR, -help, -doc [NAME], -dry-run, -threads N, -noFunctionObjects and the
// reserved -parallel, plus options an application adds. Single-dash long options as OpenFOAM users type them;
// the double-dash form is accepted too.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace op {

class CommandLine {
public:
    CommandLine(std::string executable, std::string description);

    // Application-specific options, declared before parse().
    void addFlag(const std::string& name, const std::string& help);
    void addOption(const std::string& name, const std::string& valueName, const std::string& help);
    // A flag that prints names and exits, as -listFunctionObjects prints the function objects' types.
    void addListing(const std::string& name, const std::string& help, std::vector<std::string> names);
    // Positional arguments (e.g. a file name); `required` of them must be given.
    void addArgument(const std::string& name, const std::string& help, bool required = true);

    // Parses argv. Returns false when -help was given (usage already printed). Throws InputError on bad use.
    bool parse(int argc, const char* const* argv);

    bool flag(const std::string& name) const;
    std::optional<std::string> option(const std::string& name) const;
    std::optional<std::string> argument(const std::string& name) const;

    const std::string& executable() const { return executable_; }
    const std::filesystem::path& caseDir() const { return caseDir_; }  // absolute
    int threads() const { return threads_; }
    bool dryRun() const { return dryRun_; }
    bool functionObjects() const { return !noFunctionObjects_; }
    const std::string& commandLine() const { return commandLine_; }

    std::string usage() const;

private:
    void printKeyReference(const std::string& name) const;  // -doc [NAME]
    struct OptionSpec {
        std::string name, valueName, help;
        bool isFlag;
    };
    struct ArgumentSpec {
        std::string name, help;
        bool required;
    };
    std::string executable_, description_;
    std::vector<OptionSpec> specs_;
    std::vector<ArgumentSpec> argSpecs_;
    std::map<std::string, std::vector<std::string>> listings_;
    std::map<std::string, std::string> values_;
    std::map<std::string, std::string> arguments_;
    std::filesystem::path caseDir_;
    int threads_ = 1;
    bool dryRun_ = false, noFunctionObjects_ = false;
    std::string commandLine_;
};

// Runs an application's body, turning every FatalError into "--> FATAL ERROR" on stderr and exit code 1,
// so no user ever sees a C++ exception name (see RunGuarded.hpp).

}  // namespace op

#include "core/app/RunGuarded.hpp"
