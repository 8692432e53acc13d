#pragma once
// A time-series file of a function object: postProcessing/<name>/<startTime>/<file>, one '#' header line, then
// one row per execution, flushed at once so that a crash keeps every row written. A restarted run writes into
// the folder of its own start time and never overwrites the earlier run's rows.
#include <filesystem>
#include <fstream>
#include <string>

namespace op {

class OutputFile {
public:
    OutputFile(const std::filesystem::path& caseDir, const std::string& objectName, const std::string& startTimeName,
               const std::string& fileName, const std::string& header);

    // Writes one row: the time, then the values, tab-separated, with `precision` significant digits.
    template <class... Values>
    void row(double time, const Values&... values) {
        out_ << time;
        ((out_ << '\t' << values), ...);
        out_ << '\n';
        out_.flush();
    }
    std::ofstream& stream() { return out_; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::ofstream out_;
};

}  // namespace op
