#pragma once
// Edits of dictionary *text* that change only the bytes of one entry, keeping every comment, blank
// line and the layout of the rest (what opDictionary -set / -remove do to a case file).
// Key paths use '/': "functions/probes/fields". The text is not expanded: #include and $var are
// left as written.
#include <string>

namespace op {

// Sets the value text of the entry at keyPath. A missing entry is added at the end of its parent
// dictionary, creating missing sub-dictionaries. A trailing ';' in value is optional.
std::string setEntryInText(const std::string& text, const std::string& keyPath, const std::string& value,
                           const std::string& fileName = "<string>");

// Removes every definition of the entry at keyPath (and its line, when the entry is alone on it).
// Throws InputError when there is no such entry.
std::string removeEntryFromText(const std::string& text, const std::string& keyPath,
                                const std::string& fileName = "<string>");

// Throws InputError when the text is not well-formed dictionary syntax (without expanding it).
void checkTextSyntax(const std::string& text, const std::string& fileName = "<string>");

}  // namespace op
