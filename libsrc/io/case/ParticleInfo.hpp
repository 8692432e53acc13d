#pragma once
// What genParticles recorded about a case's particles in constant/particles/particleInfo, for the solvers that
// must know the dimension (2D or 3D) and the spacing before they read anything else.
#include <filesystem>

namespace op {

// The spacing genParticles used; sets `dimension`. InputError naming the file if it is missing (run genParticles).
double readParticleSpacing(const std::filesystem::path& caseDir, int& dimension);

}  // namespace op
