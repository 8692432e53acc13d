#pragma once
// Raw pointers to the particle fields the fluid passes use, so pair loops index plain arrays. Rebind after every
// sort: a reorder moves the arrays. For wall particles `velocity` and `acceleration` are the wall's prescribed motion.
#include <array>

#include "fluid/FluidScene.hpp"

namespace op {

template <int Dim>
struct FluidFields {
    std::size_t fluidBegin = 0, fluidEnd = 0, wallBegin = 0, wallEnd = 0;
    std::array<double*, Dim> x{}, u{}, a{}, wallViscousU{};
    double* rho = nullptr;
    double* p = nullptr;
    double* m = nullptr;
    double* V = nullptr;  // the particle's initial volume (walls keep it)
    double* drho = nullptr;
    const double* Vc = nullptr;  // current volume: m / rho for fluid, the fixed volume for walls (scratch, per step)
    FluidPower* power = nullptr;  // where the rates put the energy exchanges (FluidScene.hpp); none: not computed
    const std::int64_t* structurePartner = nullptr;  // int field solidPartner: >= 0 on a structure's images

    // Adds the fields a fluid run needs (zero-filled if absent) and binds to them.
    static FluidFields bind(ParticleSet<Dim>& ps) {
        for (const char* v : {"velocity", "acceleration", "wallViscousVelocity"}) ps.addField(v, FieldType::vector);
        for (const char* s : {"density", "pressure", "mass", "volume", "densityRate"}) ps.addField(s, FieldType::scalar);
        FluidFields f;
        f.fluidBegin = ps.kindBegin(ParticleKind::fluid);
        f.fluidEnd = ps.kindEnd(ParticleKind::fluid);
        f.wallBegin = ps.kindBegin(ParticleKind::wall);
        f.wallEnd = ps.kindEnd(ParticleKind::wall);
        for (int d = 0; d < Dim; ++d) {
            f.x[d] = ps.x(d);
            f.u[d] = ps.field("velocity").data(d);
            f.a[d] = ps.field("acceleration").data(d);
            f.wallViscousU[d] = ps.field("wallViscousVelocity").data(d);
        }
        f.rho = ps.field("density").data();
        f.p = ps.field("pressure").data();
        f.m = ps.field("mass").data();
        f.V = ps.field("volume").data();
        f.drho = ps.field("densityRate").data();
        if (const IntField* partner = ps.findIntField("solidPartner")) f.structurePartner = partner->values.data();
        return f;
    }
};

}  // namespace op
