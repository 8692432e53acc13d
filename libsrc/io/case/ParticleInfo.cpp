#include "io/case/ParticleInfo.hpp"

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"

namespace op {

double readParticleSpacing(const std::filesystem::path& caseDir, int& dimension) {
    const auto file = caseDir / "constant" / "particles" / "particleInfo";
    if (!std::filesystem::is_regular_file(file))
        throw InputError("cannot find " + file.string() + ": run genParticles first");
    const Dictionary info = Dictionary::fromFile(file);
    dimension = info.get<int>("dimension");
    return info.get<double>("spacing", greaterThan(0));
}

}  // namespace op
