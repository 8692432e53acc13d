#include "vortex/summation/DirectSummation.hpp"

#include "vortex/blobs/BlobKernel.hpp"

namespace op::vortex {

static const bool registered = VelocitySummationRegistry::add<DirectSummation>("direct");

void DirectSummation::velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                                 std::vector<Vec2>& velocity) const {
    velocity.assign(targets.size(), Vec2::Zero());
    const long n = static_cast<long>(targets.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        Vec2 u = Vec2::Zero();
        for (std::size_t k = 0; k < blobs.size(); ++k)
            u += blobVelocity(targets[i] - blobs.position[k], blobs.circulation[k], blobs.core[k]);
        velocity[i] = u;
    }
}

}  // namespace op::vortex
