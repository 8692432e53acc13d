#include "core/app/CommandLine.hpp"

#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"

namespace op {

namespace po = boost::program_options;

CommandLine::CommandLine(std::string executable, std::string description)
    : executable_(std::move(executable)), description_(std::move(description)) {
    specs_.push_back({"case", "dir", "case directory (default: the current directory)", false});
    specs_.push_back({"help", "", "print this usage and exit", true});
    specs_.push_back({"doc", "[name]",
                      "list the dictionaries described for this application; -doc NAME prints one as an annotated "
                      "dictionary, -doc markdown all as Markdown",
                      true});
    specs_.push_back({"dry-run", "", "read and check every dictionary, build the scene, print the settings; write nothing", true});
    specs_.push_back({"threads", "N", "number of OpenMP threads (default: OMP_NUM_THREADS or all cores)", false});
    specs_.push_back({"noFunctionObjects", "", "do not run the function objects of controlDict", true});
    specs_.push_back({"parallel", "", "run distributed with MPI (reserved: not available yet)", true});
}

void CommandLine::addFlag(const std::string& name, const std::string& help) { specs_.push_back({name, "", help, true}); }

void CommandLine::addOption(const std::string& name, const std::string& valueName, const std::string& help) {
    specs_.push_back({name, valueName, help, false});
}

void CommandLine::addListing(const std::string& name, const std::string& help, std::vector<std::string> names) {
    specs_.push_back({name, "", help, true});
    listings_[name] = std::move(names);
}

void CommandLine::addArgument(const std::string& name, const std::string& help, bool required) {
    argSpecs_.push_back({name, help, required});
}

std::string CommandLine::usage() const {
    std::ostringstream os;
    os << "\nUsage: " << executable_ << " [OPTIONS]";
    for (const auto& a : argSpecs_) os << (a.required ? " <" : " [<") << a.name << (a.required ? ">" : ">]");
    os << "\n" << description_ << "\n";
    if (!argSpecs_.empty()) {
        os << "arguments:\n";
        for (const auto& a : argSpecs_) os << "  <" << a.name << ">" << std::string(std::max<int>(1, 18 - int(a.name.size()) - 4), ' ') << a.help << "\n";
    }
    os << "options:\n";
    auto sorted = specs_;
    std::sort(sorted.begin(), sorted.end(), [](const OptionSpec& a, const OptionSpec& b) {
        if ((a.name == "help") != (b.name == "help")) return b.name == "help";  // -help last, as users expect
        return a.name < b.name;
    });
    for (const auto& s : sorted) {
        std::string lhs = "  -" + s.name + (s.isFlag ? "" : " <" + s.valueName + ">");
        os << lhs;
        if (lhs.size() < 24) os << std::string(24 - lhs.size(), ' ');
        else os << "\n" << std::string(24, ' ');
        os << s.help << "\n";
    }
    return os.str();
}

bool CommandLine::parse(int argc, const char* const* argv) {
    commandLine_ = executable_;
    for (int i = 1; i < argc; ++i) commandLine_ += std::string(" ") + argv[i];
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a != "-doc" && a != "--doc") continue;
        const bool named = i + 1 < argc && argv[i + 1][0] != '-';
        printKeyReference(named ? argv[i + 1] : "");
        return false;
    }

    po::options_description desc;
    for (const auto& s : specs_) {
        if (s.isFlag) desc.add_options()(s.name.c_str(), "");
        else desc.add_options()(s.name.c_str(), po::value<std::string>(), "");
    }
    desc.add_options()("op-positional", po::value<std::vector<std::string>>(), "");
    po::positional_options_description positional;
    positional.add("op-positional", -1);

    po::variables_map vm;
    try {
        const int style = po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
        po::store(po::command_line_parser(argc, argv).options(desc).positional(positional).style(style).run(), vm);
        po::notify(vm);
    } catch (const po::unknown_option& e) {
        std::vector<std::string> names;
        for (const auto& s : specs_) names.push_back(s.name);
        std::string bad = e.get_option_name();
        while (!bad.empty() && bad.front() == '-') bad.erase(bad.begin());
        std::string msg = "unknown option '-" + bad + "'";
        const std::string near = nearestMatch(bad, names);
        if (!near.empty()) msg += "; did you mean '-" + near + "'?";
        throw InputError(msg + "\n" + usage());
    } catch (const po::error& e) {
        throw InputError(std::string(e.what()) + "\n" + usage());
    }

    for (const auto& s : specs_) {
        if (!vm.count(s.name)) continue;
        values_[s.name] = s.isFlag ? "true" : vm[s.name].as<std::string>();
    }
    if (flag("help")) {
        std::cout << usage();
        return false;
    }
    for (const auto& [name, names] : listings_) {
        if (!flag(name)) continue;
        for (const std::string& n : names) std::cout << n << "\n";
        return false;
    }
    if (flag("parallel"))
        throw InputError("-parallel: the distributed (MPI) mode is not available yet; run without -parallel "
                         "(use -threads N for shared-memory parallelism)");

    std::vector<std::string> positionals;
    if (vm.count("op-positional")) positionals = vm["op-positional"].as<std::vector<std::string>>();
    if (positionals.size() > argSpecs_.size())
        throw InputError("unexpected argument '" + positionals[argSpecs_.size()] + "'\n" + usage());
    for (std::size_t i = 0; i < argSpecs_.size(); ++i) {
        if (i < positionals.size()) arguments_[argSpecs_[i].name] = positionals[i];
        else if (argSpecs_[i].required) throw InputError("missing argument <" + argSpecs_[i].name + ">\n" + usage());
    }

    caseDir_ = std::filesystem::current_path();
    if (auto c = option("case")) {
        std::filesystem::path p(*c);
        if (!std::filesystem::is_directory(p)) throw InputError("-case " + *c + ": no such directory");
        caseDir_ = std::filesystem::canonical(p);
    }
    dryRun_ = flag("dry-run");
    noFunctionObjects_ = flag("noFunctionObjects");
    threads_ = omp_get_max_threads();
    if (auto t = option("threads")) {
        char* end = nullptr;
        const long n = std::strtol(t->c_str(), &end, 10);
        if (end == t->c_str() || *end != '\0' || n < 1 || n > 4096)
            throw InputError("-threads " + *t + ": expected a whole number of threads >= 1");
        threads_ = static_cast<int>(n);
    }
    omp_set_num_threads(threads_);
    return true;
}

void CommandLine::printKeyReference(const std::string& name) const {
    const std::vector<const KeyReference*> own = keyReferencesOf(executable_);
    if (name.empty()) {
        std::cout << "Dictionaries of " << executable_ << " described key by key (-doc NAME prints one as an annotated "
                  << "dictionary, -doc markdown all as Markdown):\n";
        for (const KeyReference* r : own) std::cout << "  " << r->name << " (" << r->file << "): " << r->summary << "\n";
        if (own.empty()) std::cout << "  none yet\n";
        return;
    }
    if (name == "markdown") {
        std::cout << "# " << executable_ << ": dictionary keys\n\nGenerated by `" << executable_
                  << " -doc markdown` from the descriptions beside the code that reads each key.\n";
        for (const KeyReference* r : own) std::cout << "\n" << r->markdown();
        return;
    }
    if (const KeyReference* r = KeyReference::find(name)) {
        std::cout << r->annotated();
        return;
    }
    std::vector<std::string> names{"markdown"};
    for (const KeyReference* r : KeyReference::all()) names.push_back(r->name);
    const std::string near = nearestMatch(name, names);
    std::string list;
    for (const std::string& n : names) list += " " + n;
    throw InputError("-doc " + name + ": no such dictionary; described:" + list +
                     (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

bool CommandLine::flag(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> CommandLine::option(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::optional<std::string> CommandLine::argument(const std::string& name) const {
    auto it = arguments_.find(name);
    if (it == arguments_.end()) return std::nullopt;
    return it->second;
}

}  // namespace op
