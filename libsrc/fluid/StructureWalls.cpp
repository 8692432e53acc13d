#include "fluid/StructureWalls.hpp"

#include "core/Error.hpp"

namespace op {

template <int Dim>
StructureWalls<Dim>::StructureWalls(const ParticleSet<Dim>& fluid, const ParticleSet<Dim>& solid, double t0)
    : t0_(t0) {
    const IntField* partner = fluid.findIntField("solidPartner");
    if (!partner) return;
    std::vector<std::size_t> images;
    for (std::size_t k = fluid.kindBegin(ParticleKind::wall); k < fluid.kindEnd(ParticleKind::wall); ++k)
        if (partner->values[k] >= 0) images.push_back(k);
    if (images.empty()) return;
    std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = std::numeric_limits<std::int64_t>::min();
    for (std::size_t k : images) lo = std::min(lo, partner->values[k]), hi = std::max(hi, partner->values[k]);
    idMin_ = lo;
    slotOfId_.assign(static_cast<std::size_t>(hi - lo + 1), -1);
    const Field* a = fluid.findField("acceleration");  // absent at a first start: a0 = 0
    for (std::size_t k : images) {
        const std::int64_t id = partner->values[k];
        int& s = slotOfId_[static_cast<std::size_t>(id - lo)];
        if (s >= 0) throw FatalError("two wall particles are images of solid particle " + std::to_string(id));
        s = static_cast<int>(ids_.size());
        ids_.push_back(id);
        a0_.push_back(a ? vectorAt<Dim>(*a, k) : Vec<Dim>::Zero());
    }
    x0_.assign(ids_.size(), Vec<Dim>::Zero());
    u0_ = x0_, force_ = x0_;
    readSolid(solid);
    std::size_t found = 0;
    for (std::size_t i = 0; i < solid.size(); ++i) found += slot(solid.ids()[i]) >= 0;
    if (found != ids_.size())
        throw InputError("the wall particles of the start folder are images of " + std::to_string(ids_.size()) +
                         " solid particles, but only " + std::to_string(found) +
                         " of those are in its solid.vtp: the folder was not written by fsiCoupled together");
}

template <int Dim>
void StructureWalls<Dim>::addImages(ParticleSet<Dim>& fluid, const ParticleSet<Dim>& solid,
                                    const std::vector<std::size_t>& wetted) {
    std::int64_t next = 0;
    for (auto id : fluid.ids()) next = std::max(next, id + 1);
    for (auto id : solid.ids()) next = std::max(next, id + 1);
    fluid.addIntField("solidPartner", -1);
    fluid.addIntField("region", -1);
    fluid.addField("volume", FieldType::scalar);
    fluid.addField("velocity", FieldType::vector);
    const Field& volume = solid.field("volume");
    const Field& velocity = solid.field("velocity");
    const auto& region = solid.intField("region").values;
    for (std::size_t i : wetted) {
        const std::size_t k = fluid.append(solid.position(i), ParticleKind::wall, next++);
        fluid.intField("solidPartner").values[k] = solid.ids()[i];
        fluid.intField("region").values[k] = region[i];
        fluid.field("volume")(k) = volume(i);
        for (int d = 0; d < Dim; ++d) fluid.field("velocity")(k, d) = velocity(i, d);
    }
    fluid.sortByKind();
}

template <int Dim>
void StructureWalls<Dim>::readSolid(const ParticleSet<Dim>& solid) {
    const Field& u = solid.field("velocity");
    for (std::size_t i = 0; i < solid.size(); ++i) {
        const int s = slot(solid.ids()[i]);
        if (s < 0) continue;
        x0_[static_cast<std::size_t>(s)] = solid.position(i);
        u0_[static_cast<std::size_t>(s)] = vectorAt<Dim>(u, i);
    }
}

template <int Dim>
void StructureWalls<Dim>::start(const ParticleSet<Dim>& solid, double t0) {
    if (empty()) return;
    readSolid(solid);
    t0_ = t0;
}

template <int Dim>
void StructureWalls<Dim>::finish(const ParticleSet<Dim>& solid, double t1) {
    if (empty()) return;
    const double dt = t1 - t0_;
    const std::vector<Vec<Dim>> u0 = u0_;
    readSolid(solid);
    for (std::size_t s = 0; s < ids_.size(); ++s)
        a0_[s] = useAcceleration_ ? Vec<Dim>((u0_[s] - u0[s]) / dt) : Vec<Dim>::Zero();
    t0_ = t1;
}

template <int Dim>
void StructureWalls<Dim>::place(FluidFields<Dim>& f, const ParticleSet<Dim>& ps, double t) const {
    if (empty()) return;
    const auto& partner = ps.intField("solidPartner").values;
    const double tau = t - t0_;
    for (std::size_t k = f.wallBegin; k < f.wallEnd; ++k) {
        if (partner[k] < 0) continue;
        const auto s = static_cast<std::size_t>(slot(partner[k]));
        for (int d = 0; d < Dim; ++d) {
            f.x[d][k] = x0_[s][d] + tau * u0_[s][d] + 0.5 * tau * tau * a0_[s][d];
            f.u[d][k] = u0_[s][d] + tau * a0_[s][d];
            f.a[d][k] = a0_[s][d];
        }
    }
}

template class StructureWalls<2>;
template class StructureWalls<3>;

}  // namespace op
