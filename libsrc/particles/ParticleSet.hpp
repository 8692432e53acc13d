#pragma once
// Structure-of-arrays particle storage. Every field component is one contiguous array of double, so inner loops
// read unit-stride memory and vectorise. Particles of one kind (fluid, wall, solid, rigid) sit in one contiguous
// range, in that order, so interaction loops need no branch on kind. Global ids survive every re-sort.
#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Vector.hpp"

namespace op {

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1, solid = 2, rigid = 3 };
inline constexpr int nParticleKinds = 4;
inline constexpr std::array<const char*, nParticleKinds> particleKindNames{"fluid", "wall", "solid", "rigid"};

inline const char* kindName(ParticleKind k) { return particleKindNames[static_cast<int>(k)]; }
// Throws InputError naming the valid kinds if `name` is not one of them.
ParticleKind kindFromName(const std::string& name);

enum class FieldType : std::uint8_t { scalar, vector, symmTensor, tensor };

// Components stored for a field type: vector Dim, symmetric tensor 3 (2D: xx xy yy) or 6 (3D: xx xy xz yy yz zz),
// full tensor Dim*Dim (row-major).
constexpr int nComponents(FieldType type, int dim) {
    switch (type) {
        case FieldType::scalar: return 1;
        case FieldType::vector: return dim;
        case FieldType::symmTensor: return dim == 2 ? 3 : 6;
        case FieldType::tensor: return dim * dim;
    }
    return 1;
}
const char* fieldTypeName(FieldType type);

// A named per-particle field of double values, one array per component.
struct Field {
    std::string name;
    FieldType type = FieldType::scalar;
    std::vector<std::vector<double>> comp;

    int nComp() const { return static_cast<int>(comp.size()); }
    double* data(int c = 0) { return comp[c].data(); }
    const double* data(int c = 0) const { return comp[c].data(); }
    double& operator()(std::size_t i, int c = 0) { return comp[c][i]; }
    double operator()(std::size_t i, int c = 0) const { return comp[c][i]; }
};

// Particle i's value of a vector field, as a Vec.
template <int Dim>
Vec<Dim> vectorAt(const Field& f, std::size_t i) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = f(i, d);
    return v;
}

// A named per-particle integer field (region index, body index ...).
struct IntField {
    std::string name;
    std::vector<std::int64_t> values;
};

template <int Dim>
class ParticleSet {
    static_assert(Dim == 2 || Dim == 3, "particles live in 2D or 3D");

public:
    static constexpr int dim = Dim;

    ParticleSet() {
        auto& p = addField("position", FieldType::vector);
        (void)p;
    }

    std::size_t size() const { return ids_.size(); }
    bool empty() const { return ids_.empty(); }

    // --- positions (double, SoA) -------------------------------------------------------------
    Field& positions() { return fields_[0]; }
    const Field& positions() const { return fields_[0]; }
    double* x(int d) { return fields_[0].data(d); }
    const double* x(int d) const { return fields_[0].data(d); }
    Vec<Dim> position(std::size_t i) const {
        Vec<Dim> r;
        for (int d = 0; d < Dim; ++d) r[d] = fields_[0].comp[d][i];
        return r;
    }
    void setPosition(std::size_t i, const Vec<Dim>& r) {
        for (int d = 0; d < Dim; ++d) fields_[0].comp[d][i] = r[d];
    }

    // --- identity -----------------------------------------------------------------------------
    std::vector<std::int64_t>& ids() { return ids_; }
    const std::vector<std::int64_t>& ids() const { return ids_; }
    std::vector<std::uint8_t>& kinds() { return kinds_; }
    const std::vector<std::uint8_t>& kinds() const { return kinds_; }
    ParticleKind kind(std::size_t i) const { return static_cast<ParticleKind>(kinds_[i]); }

    // Contiguous range [kindBegin, kindEnd) of one kind; valid after sortByKind() or any reorder that keeps kinds.
    std::size_t kindBegin(ParticleKind k) const { return kindOffsets_[static_cast<int>(k)]; }
    std::size_t kindEnd(ParticleKind k) const { return kindOffsets_[static_cast<int>(k) + 1]; }
    std::size_t count(ParticleKind k) const { return kindEnd(k) - kindBegin(k); }

    // --- named fields (a reference from addField stays valid only until the next addField) -----
    Field& addField(const std::string& name, FieldType type, double initial = 0.0) {
        if (Field* f = findField(name)) {
            if (f->type != type) throw FatalError("field '" + name + "' exists with another type");
            return *f;
        }
        Field f;
        f.name = name;
        f.type = type;
        f.comp.assign(nComponents(type, Dim), std::vector<double>(size(), initial));
        fields_.push_back(std::move(f));
        return fields_.back();
    }
    IntField& addIntField(const std::string& name, std::int64_t initial = 0) {
        if (IntField* f = findIntField(name)) return *f;
        intFields_.push_back({name, std::vector<std::int64_t>(size(), initial)});
        return intFields_.back();
    }
    bool removeField(const std::string& name) {
        auto it = std::find_if(fields_.begin() + 1, fields_.end(), [&](const Field& f) { return f.name == name; });
        if (it == fields_.end()) return false;
        fields_.erase(it);
        return true;
    }
    Field* findField(const std::string& name) {
        for (auto& f : fields_)
            if (f.name == name) return &f;
        return nullptr;
    }
    const Field* findField(const std::string& name) const {
        for (auto& f : fields_)
            if (f.name == name) return &f;
        return nullptr;
    }
    IntField* findIntField(const std::string& name) {
        for (auto& f : intFields_)
            if (f.name == name) return &f;
        return nullptr;
    }
    const IntField* findIntField(const std::string& name) const {
        for (auto& f : intFields_)
            if (f.name == name) return &f;
        return nullptr;
    }
    Field& field(const std::string& name) {
        if (Field* f = findField(name)) return *f;
        throw FatalError("no particle field named '" + name + "'");
    }
    const Field& field(const std::string& name) const {
        if (const Field* f = findField(name)) return *f;
        throw FatalError("no particle field named '" + name + "'");
    }
    IntField& intField(const std::string& name) {
        if (IntField* f = findIntField(name)) return *f;
        throw FatalError("no particle integer field named '" + name + "'");
    }
    const IntField& intField(const std::string& name) const {
        if (const IntField* f = findIntField(name)) return *f;
        throw FatalError("no particle integer field named '" + name + "'");
    }
    // All double fields; fields()[0] is "position".
    std::vector<Field>& fields() { return fields_; }
    const std::vector<Field>& fields() const { return fields_; }
    std::vector<IntField>& intFields() { return intFields_; }
    const std::vector<IntField>& intFields() const { return intFields_; }

    // --- size changes ---------------------------------------------------------------------------
    void resize(std::size_t n) {
        ids_.resize(n, 0);
        kinds_.resize(n, 0);
        for (auto& f : fields_)
            for (auto& c : f.comp) c.resize(n, 0.0);
        for (auto& f : intFields_) f.values.resize(n, 0);
        updateKindOffsets();
    }
    // Appends one particle with every field zero; returns its index. Call sortByKind() after a batch of appends.
    std::size_t append(const Vec<Dim>& r, ParticleKind k, std::int64_t id) {
        const std::size_t i = size();
        resize(i + 1);
        setPosition(i, r);
        kinds_[i] = static_cast<std::uint8_t>(k);
        ids_[i] = id;
        updateKindOffsets();
        return i;
    }

    // Reorders every field: new[i] = old[order[i]]. `order` must be a permutation of 0..size()-1.
    void reorder(const std::vector<std::size_t>& order) {
        if (order.size() != size()) throw FatalError("particle reorder: permutation has the wrong size");
        std::vector<double> tmp(size());
        for (auto& f : fields_)
            for (auto& c : f.comp) permute(c, order, tmp);
        std::vector<std::int64_t> tmpi(size());
        permute(ids_, order, tmpi);
        for (auto& f : intFields_) permute(f.values, order, tmpi);
        std::vector<std::uint8_t> tmpk(size());
        permute(kinds_, order, tmpk);
        updateKindOffsets();
    }

    // Stable sort by kind, so that each kind occupies one contiguous range.
    void sortByKind() {
        std::vector<std::size_t> order(size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return kinds_[a] < kinds_[b]; });
        reorder(order);
    }

    // Recomputes the kind ranges and notes whether the kinds are in non-decreasing order.
    void updateKindOffsets() {
        kindOffsets_.fill(0);
        std::array<std::size_t, nParticleKinds> counts{};
        bool sorted = true;
        for (std::size_t i = 0; i < size(); ++i) {
            counts[kinds_[i]]++;
            if (i > 0 && kinds_[i] < kinds_[i - 1]) sorted = false;
        }
        for (int k = 0; k < nParticleKinds; ++k) kindOffsets_[k + 1] = kindOffsets_[k] + counts[k];
        kindsSorted_ = sorted;
    }
    bool kindsSorted() const { return kindsSorted_; }

private:
    template <class T>
    static void permute(std::vector<T>& v, const std::vector<std::size_t>& order, std::vector<T>& tmp) {
        const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static) if (n > 20000)
        for (std::ptrdiff_t i = 0; i < n; ++i) tmp[i] = v[order[i]];
        v.swap(tmp);
    }

    std::vector<Field> fields_;
    std::vector<IntField> intFields_;
    std::vector<std::int64_t> ids_;
    std::vector<std::uint8_t> kinds_;
    std::array<std::size_t, nParticleKinds + 1> kindOffsets_{};
    bool kindsSorted_ = true;
};

}  // namespace op
