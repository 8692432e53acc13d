#include "functionObjects/OutputFile.hpp"

#include "core/Error.hpp"

namespace op {

OutputFile::OutputFile(const std::filesystem::path& caseDir, const std::string& objectName,
                       const std::string& startTimeName, const std::string& fileName, const std::string& header)
    : path_(caseDir / "postProcessing" / objectName / startTimeName / fileName) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    out_.open(path_, std::ios::out | std::ios::trunc);
    if (!out_) throw FatalError("cannot write " + path_.string());
    out_.precision(10);
    out_ << "# " << header << '\n';
    out_.flush();
}

}  // namespace op
