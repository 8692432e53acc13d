#pragma once
// A region of space that particles fill on a lattice. Each shape is one file and registers itself by the
// `type` name users write in system/genParticlesDict.
#include <memory>
#include <string>

#include "core/Vector.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/selection/Registry.hpp"

namespace op {

template <int Dim>
class Shape {
public:
    virtual ~Shape() = default;
    virtual bool contains(const Vec<Dim>& p) const = 0;
    // An axis-aligned box that holds the shape (used to bound the lattice scan).
    virtual void bounds(Vec<Dim>& lo, Vec<Dim>& hi) const = 0;
    // The axis-aligned faces the dictionary gives, where a shape has them (a box's sides, a tank's inner walls):
    // the generator reports where the lattice puts them.
    virtual bool faces(Vec<Dim>& /*lo*/, Vec<Dim>& /*hi*/) const { return false; }
};

// Shapes are constructed from their dictionary and the lattice spacing (a tank needs it for its wall layers).
struct ShapeContext {
    double spacing = 0;
    int wallLayers = 0;  // layers of wall particles that cover the kernel support
};

template <int Dim>
using ShapeRegistry = Registry<Shape<Dim>, const Dictionary&, const ShapeContext&>;

// Builds the shape a region dictionary describes, including its `subtract` list of shapes.
template <int Dim>
std::unique_ptr<Shape<Dim>> makeShape(const Dictionary& dict, const ShapeContext& ctx);

// Reads a point of the right dimension; the error names the file, line and key.
template <int Dim>
Vec<Dim> readPoint(const Dictionary& dict, const std::string& key);

}  // namespace op
