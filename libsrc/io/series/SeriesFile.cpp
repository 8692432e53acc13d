#include "io/series/SeriesFile.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace op {

std::string formatTimeValue(double value) {
    if (!std::isfinite(value)) throw FatalError("cannot write the non-finite time " + std::to_string(value));
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, r.ptr);
}

namespace {

// A small JSON reader, tolerant where ParaView's is (whitespace, a trailing comma, unknown keys).
class JsonCursor {
public:
    JsonCursor(const std::string& s, const std::string& source) : s_(s), source_(source) {}

    [[noreturn]] void fail(const std::string& what) const {
        int line = 1;
        for (std::size_t k = 0; k < std::min(i_, s_.size()); ++k)
            if (s_[k] == '\n') ++line;
        throw InputError("series file '" + source_ + "' line " + std::to_string(line) + ": " + what);
    }
    void skipSpace() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    char peek() {
        skipSpace();
        return i_ < s_.size() ? s_[i_] : '\0';
    }
    bool atEnd() { return peek() == '\0' && i_ >= s_.size(); }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    bool accept(char c) {
        if (peek() != c) return false;
        ++i_;
        return true;
    }
    std::string string() {
        expect('"');
        std::string out;
        while (true) {
            if (i_ >= s_.size()) fail("unterminated string");
            const char c = s_[i_++];
            if (c == '"') return out;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= s_.size()) fail("unterminated string");
            const char e = s_[i_++];
            switch (e) {
                case 'n':
                    out += '\n';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'u': {
                    unsigned code = 0;
                    if (i_ + 4 > s_.size() || std::from_chars(&s_[i_], &s_[i_] + 4, code, 16).ptr != &s_[i_] + 4)
                        fail("bad \\u escape");
                    if (code > 127) fail("non-ASCII \\u escapes are not supported");
                    out += static_cast<char>(code);
                    i_ += 4;
                    break;
                }
                default:
                    out += e;  // \" \\ \/
            }
        }
    }
    double number() {
        skipSpace();
        double x = 0;
        auto r = std::from_chars(s_.data() + i_, s_.data() + s_.size(), x);
        if (r.ec != std::errc() || r.ptr == s_.data() + i_) fail("expected a number");
        i_ = static_cast<std::size_t>(r.ptr - s_.data());
        return x;
    }
    // Skips a value of any kind (unknown keys).
    void skipValue() {
        const char c = peek();
        if (c == '"') {
            string();
        } else if (c == '{' || c == '[') {
            const char close = c == '{' ? '}' : ']';
            ++i_;
            while (!accept(close)) {
                if (c == '{') {
                    string();
                    expect(':');
                }
                skipValue();
                if (!accept(',') && peek() != close) fail(std::string("expected ',' or '") + close + "'");
            }
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            number();
        } else {
            for (const char* word : {"true", "false", "null"}) {
                if (s_.compare(i_, std::char_traits<char>::length(word), word) == 0) {
                    i_ += std::char_traits<char>::length(word);
                    return;
                }
            }
            fail("unexpected character");
        }
    }

private:
    const std::string& s_;
    const std::string& source_;
    std::size_t i_ = 0;
};

std::string jsonEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out;
}

}  // namespace

SeriesFile::SeriesFile(std::filesystem::path path) : path_(std::move(path)) {}

SeriesFile SeriesFile::load(const std::filesystem::path& path) {
    SeriesFile series(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (std::filesystem::exists(path)) throw InputError("cannot read series file '" + path.string() + "'");
        return series;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    series.entries_ = parse(ss.str(), path.string());
    return series;
}

std::vector<SeriesFile::Entry> SeriesFile::parse(const std::string& json, const std::string& source) {
    JsonCursor j(json, source);
    std::vector<Entry> entries;
    bool haveVersion = false, haveFiles = false;
    j.expect('{');
    while (!j.accept('}')) {
        const std::string key = j.string();
        j.expect(':');
        if (key == "file-series-version") {
            const std::string v = j.string();
            if (v.empty() || v[0] != '1') j.fail("unsupported file-series-version '" + v + "'");
            haveVersion = true;
        } else if (key == "files") {
            haveFiles = true;
            j.expect('[');
            while (!j.accept(']')) {
                Entry e;
                if (j.peek() == '"') {  // a bare name: ParaView then uses the index as time
                    e.name = j.string();
                    e.time = static_cast<double>(entries.size());
                } else {
                    bool haveName = false, haveTime = false;
                    j.expect('{');
                    while (!j.accept('}')) {
                        const std::string k = j.string();
                        j.expect(':');
                        if (k == "name") {
                            e.name = j.string();
                            haveName = true;
                        } else if (k == "time") {
                            e.time = j.number();
                            haveTime = true;
                        } else {
                            j.skipValue();
                        }
                        if (!j.accept(',') && j.peek() != '}') j.fail("expected ',' or '}'");
                    }
                    if (!haveName) j.fail("a file entry has no \"name\"");
                    if (!haveTime) j.fail("the entry of \"" + e.name + "\" has no \"time\"");
                }
                entries.push_back(std::move(e));
                if (!j.accept(',') && j.peek() != ']') j.fail("expected ',' or ']'");
            }
        } else {
            j.skipValue();
        }
        if (!j.accept(',') && j.peek() != '}') j.fail("expected ',' or '}'");
    }
    if (!j.atEnd()) j.fail("unexpected text after the closing '}'");
    if (!haveVersion || !haveFiles) j.fail("\"file-series-version\" and \"files\" are both required");
    return entries;
}

void SeriesFile::truncateFrom(double time) {
    std::erase_if(entries_, [time](const Entry& e) { return e.time >= time; });
}

void SeriesFile::addEntry(const std::string& name, double time) {
    truncateFrom(time);
    std::erase_if(entries_, [&name](const Entry& e) { return e.name == name; });
    entries_.push_back({name, time});
}

bool SeriesFile::removeEntry(const std::string& name) {
    return std::erase_if(entries_, [&name](const Entry& e) { return e.name == name; }) > 0;
}

std::string SeriesFile::text() const {
    std::string s = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < entries_.size(); ++k) {
        s += "    { \"name\" : \"" + jsonEscape(entries_[k].name) +
             "\", \"time\" : " + formatTimeValue(entries_[k].time) + " }";
        s += k + 1 < entries_.size() ? ",\n" : "\n";
    }
    s += "  ]\n}\n";
    return s;
}

void SeriesFile::write() const {
    writeFileAtomically(path_, text());
}

}  // namespace op
