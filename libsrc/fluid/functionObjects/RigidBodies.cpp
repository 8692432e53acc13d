#include "fluid/functionObjects/RigidBodies.hpp"

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& rigidBodiesOutputKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "rigidBodies",
        "Each floating body's position, velocity, rotation and the fluid, mooring and contact forces on it",
        {"deltaSphFluid", "fsiCoupled"}, {}, constructs<RigidBodies<2>>());
    return reference;
}

}  // namespace

template <int Dim>
void RigidBodies<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    if (scene.bodies.empty())
        throw InputError("function object '" + this->name() +
                         "': the case has no floating bodies (constant/rigidBodies)");
    for (const auto& b : scene.bodies) {
        auto it = files_.find(b.name);
        if (it == files_.end()) {
            std::string header =
                Dim == 2 ? "Time\tx\ty\tux\tuy\tangle\tomega\tFfluid_x\tFfluid_y\tTfluid\tFmooring_x\tFmooring_y"
                           "\tFcontact_x\tFcontact_y"
                         : "Time\tx\ty\tz\tux\tuy\tuz\trx\try\trz\twx\twy\twz\tFfluid_x\tFfluid_y\t"
                           "Ffluid_z\tTfluid_x\tTfluid_y\tTfluid_z\tFmooring_x\tFmooring_y\tFmooring_z"
                           "\tFcontact_x\tFcontact_y\tFcontact_z";
            for (std::size_t k = 0; k < b.mooringTensions.size(); ++k) header += "\tT_line" + std::to_string(k);
            it = files_
                     .emplace(std::piecewise_construct, std::forward_as_tuple(b.name),
                              std::forward_as_tuple(this->caseDir(), this->name(), this->startTimeName(),
                                                    b.name + ".dat", header))
                     .first;
        }
        std::ostream& out = it->second.stream();
        out << time.value();
        auto put = [&](const auto& v) {
            for (int d = 0; d < static_cast<int>(v.size()); ++d) out << '\t' << v[d];
        };
        put(b.centre), put(b.velocity), put(b.rotation), put(b.omega), put(b.fluidForce), put(b.fluidTorque);
        put(b.mooringForce), put(b.contactForce);
        for (double t : b.mooringTensions) out << '\t' << t;
        out << '\n';
        out.flush();
    }
}

template class RigidBodies<2>;
template class RigidBodies<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<RigidBodies<2>>("rigidBodies") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<RigidBodies<3>>("rigidBodies");
const bool described = (rigidBodiesOutputKeys(), true);
}

}  // namespace op
