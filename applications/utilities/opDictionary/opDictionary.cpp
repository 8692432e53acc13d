// opDictionary: query and edit dictionaries from scripts (the foamDictionary analogue).
//   opDictionary FILE                          print the expanded dictionary
//   opDictionary FILE -entry a/b [-value]      print one entry (or only its value)
//   opDictionary FILE -entry a/b -set V        change the value in the file, keeping its layout
//   opDictionary FILE -set a/b=V               the same
//   opDictionary FILE -entry a/b -remove       remove the entry from the file
//   opDictionary FILE [-entry a] -keywords     list the keys
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/DictionaryEditor.hpp"

namespace {

namespace fs = std::filesystem;

const char* usage =
    "Usage: opDictionary FILE [OPTIONS]\n"
    "Print, query or edit a dictionary file.\n"
    "\n"
    "  (no option)         print the expanded dictionary (#include, $var and #calc resolved)\n"
    "  -entry a/b          print the entry b of sub-dictionary a\n"
    "  -value              with -entry: print only the value (e.g. for Allrun scripts)\n"
    "  -keywords           list the keys of the file, or of the -entry sub-dictionary\n"
    "  -set VALUE          with -entry: change the value in the file, keeping comments and layout;\n"
    "                      a missing entry is added (with missing sub-dictionaries)\n"
    "  -set a/b=VALUE      the same without -entry\n"
    "  -remove             with -entry: remove the entry from the file\n"
    "  -help               print this message\n";

struct Options {
    std::string file;
    std::optional<std::string> entry, set;
    bool value = false, remove = false, keywords = false;
};

[[noreturn]] void badUsage(const std::string& message) {
    std::cerr << "--> FATAL ERROR: " << message << "\n\n" << usage;
    std::exit(1);
}

Options parseArguments(int argc, char** argv) {
    Options o;
    for (int k = 1; k < argc; ++k) {
        std::string a = argv[k];
        if (a.size() > 2 && a[0] == '-' && a[1] == '-') a = a.substr(1);  // --entry works too
        auto argument = [&](const std::string& option) {
            if (k + 1 >= argc) badUsage("option " + option + " needs an argument");
            return std::string(argv[++k]);
        };
        if (a == "-help" || a == "-h") {
            std::cout << usage;
            std::exit(0);
        } else if (a == "-entry") {
            o.entry = argument(a);
        } else if (a == "-set") {
            o.set = argument(a);
        } else if (a == "-value") {
            o.value = true;
        } else if (a == "-remove") {
            o.remove = true;
        } else if (a == "-keywords") {
            o.keywords = true;
        } else if (!a.empty() && a[0] == '-' && a.size() > 1) {
            badUsage("unknown option '" + a + "'");
        } else if (o.file.empty()) {
            o.file = a;
        } else {
            badUsage("more than one file given ('" + o.file + "' and '" + a + "')");
        }
    }
    if (o.file.empty()) badUsage("no dictionary file given");
    if (o.set && !o.entry) {
        std::size_t eq = o.set->find('=');
        if (eq == std::string::npos || eq == 0) badUsage("-set without -entry takes a/b=VALUE");
        o.entry = o.set->substr(0, eq);
        o.set = o.set->substr(eq + 1);
    }
    int actions = (o.set ? 1 : 0) + (o.remove ? 1 : 0) + (o.keywords ? 1 : 0) + (o.value ? 1 : 0);
    if (actions > 1) badUsage("use only one of -set, -remove, -keywords and -value");
    if ((o.remove || o.value) && !o.entry) badUsage(std::string(o.remove ? "-remove" : "-value") + " needs -entry");
    return o;
}

std::string readText(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw op::FatalError(file + ": cannot open the file");
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

// Write next to the file and rename over it, so a reader never sees half a file.
void writeAtomically(const std::string& file, const std::string& text) {
    fs::path target(file);
    fs::path tmp = target;
    tmp += ".opDictionary." + std::to_string(::getpid()) + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw op::FatalError(file + ": cannot write the file");
        }
    }
    std::error_code ec;
    fs::permissions(tmp, fs::status(target, ec).permissions(), ec);
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw op::FatalError(file + ": cannot replace the file");
    }
}

// Follows a/b/c through sub-dictionaries; each step may match a regular-expression key.
const op::Entry& findPath(const op::Dictionary& top, const std::string& path) {
    const op::Dictionary* d = &top;
    std::string rest = path, done;
    while (true) {
        std::size_t slash = rest.find('/');
        std::string key = rest.substr(0, slash);
        const op::Entry* e = d->findEntry(key);
        if (!e) {
            std::string near = op::nearestMatch(key, d->keys());
            d->failAt(key, "not found" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
        }
        if (slash == std::string::npos) return *e;
        if (!e->isDict()) d->failAt(key, "is not a sub-dictionary, so '" + path + "' cannot be found");
        d = &e->dict();
        rest = rest.substr(slash + 1);
    }
}

int run(const Options& o) {
    if (o.set || o.remove) {
        std::string text = readText(o.file);
        std::string edited = o.set ? op::setEntryInText(text, *o.entry, *o.set, o.file)
                                   : op::removeEntryFromText(text, *o.entry, o.file);
        op::checkTextSyntax(edited, o.file);  // never write a file that no longer parses
        writeAtomically(o.file, edited);
        return 0;
    }
    op::Dictionary dict = op::Dictionary::fromFile(o.file);
    if (!o.entry) {
        if (o.keywords) {
            for (const std::string& k : dict.keys()) std::cout << k << '\n';
        } else {
            std::cout << dict.toString();
        }
        return 0;
    }
    const op::Entry& e = findPath(dict, *o.entry);
    if (o.keywords) {
        if (!e.isDict()) throw op::InputError(e.pos().where() + ": key '" + *o.entry + "': is not a sub-dictionary");
        for (const std::string& k : e.dict().keys()) std::cout << k << '\n';
    } else if (o.value) {
        std::cout << (e.isDict() ? e.dict().toString() : op::joinTokens(e.tokens()) + "\n");
    } else {
        if (e.isDict()) {
            std::cout << op::quoteKeyword(e.keyword(), e.isPattern()) << "\n{\n" << e.dict().toString(4) << "}\n";
        } else {
            std::cout << op::quoteKeyword(e.keyword(), e.isPattern()) << ' ' << op::joinTokens(e.tokens()) << ";\n";
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o = parseArguments(argc, argv);
    try {
        return run(o);
    } catch (const op::FatalError& e) {
        std::cerr << "--> FATAL ERROR: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "--> FATAL ERROR: " << e.what() << '\n';
        return 1;
    }
}
