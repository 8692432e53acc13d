#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

const KeyReference& addFunctionObjectKeys(const std::string& type, const std::string& summary,
                                          std::vector<std::string> usedBy, std::vector<KeyDescription> own,
                                          FunctionObjectConstructor construct, const std::string& family) {
    std::vector<KeyDescription> keys{
        {.name = "<name>",
         .type = "dictionary",
         .example = type,
         .meaning = "one function object in controlDict's functions { }; its name is yours (the postProcessing "
                    "folder's)"},
        {.name = "<name>/type", .type = "word", .example = type, .choices = {type}, .meaning = "the function object"},
    };
    for (KeyDescription& k : functionObjectControlKeys()) keys.push_back(std::move(k));
    for (KeyDescription& k : own) keys.push_back(std::move(k));
    const std::string name = family + "/" + type;
    const std::string where = family == "solidFunctionObject"
                                  ? " (an entry of controlDict's functions { }; fsiCoupled's solidFunctions { })"
                                  : " (an entry of controlDict's functions { })";
    return KeyReference::add({
        .name = name,
        .file = "system/controlDict",
        .summary = summary + where,
        .usedBy = std::move(usedBy),
        .keys = std::move(keys),
        .reader =
            [construct, name](const Dictionary& d) {
                const Time time(".", TimeControls::read(Dictionary::fromString(
                                         "startFrom startTime; endTime 1; deltaT 0.1; writeInterval 1;",
                                         "the key reference " + name)));
                for (const auto& e : d.entries()) {
                    d.markUsed(e.keyword());
                    const Dictionary& fd = e.dict();
                    (void)fd.getOrDefault<bool>("enabled", true);  // as FunctionObjectList reads it
                    construct(e.keyword(), fd, time);
                    fd.checkUnused();
                }
            },
    });
}

}  // namespace op
