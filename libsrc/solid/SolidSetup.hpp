#pragma once
// Reads an sphSolidFoam case:
//   constant/particles/particleInfo   regions (index, material) as genParticles wrote them
//   constant/solidProperties          materials { <name> { density; youngsModulus; shearModulus | poissonsRatio;
//                                                          constitutiveModel { type ...; } } }
//                                     constraints { <region> { type fixed; } | { type prescribedVelocity;
//                                                   times (t0 t1 ...); values ((u v [w]) ...); } }
//                                     bodies { <body> { regions (r1 r2 ...); } }   (absent: one body of all regions)
//                                     contact { type penalty | none; stiffness; damping; friction; distance; }
//                                     symmetryPlanes { <name> { normal x | y | z; position; } }
//                                     moorings { <name> { type linearSpring | catenary; ...; radius; } }
//                                                (SolidMooring.hpp; catenary lines need gravity)
//                                     loads { <name> { type panelPressure; file ...; } }   (2D; PanelPressureLoad.hpp)
//   system/sphSchemes                 the solid's schemes: solidSchemesKeys() below
#include <filesystem>
#include <string>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "solid/SolidScene.hpp"

namespace op {

struct SolidCaseDictionaries {
    Dictionary particleInfo, solidProperties, sphSchemes;
    std::filesystem::path caseDir;  // resolves the files the dictionaries name
    // The schemes are system/<schemes>: sphSchemes for sphSolidFoam, solidSchemes beside the fluid's in fsiCoupled.
    static SolidCaseDictionaries read(const std::filesystem::path& caseDir, const std::string& schemes = "sphSchemes");
    void checkUnused() const;
};

// Everything but the particles; also the region index -> (material index, constraint) maps used by assignRegions.
template <int Dim>
struct SolidCaseSetup {
    SolidScene<Dim> scene;              // particles empty
    std::vector<int> regionMaterial;    // by region index
    std::vector<int> regionConstraint;  // by region index: -1 free, 0 fixed, k > 0 prescribed velocity k-1
    std::vector<int> regionBody;        // by region index
};

// The solid's schemes (system/sphSchemes of sphSolidFoam, system/solidSchemes of fsiCoupled), each key described in
// solidSchemesKeys() (SolidSetup.cpp): -doc solidSchemes.
const KeyReference& solidSchemesKeys();
void readSolidSchemes(const Dictionary& schemes, double dx, SolidNumerics& numerics);

// gravity: on every free particle (fsiCoupled's constant/g; sphSolidFoam has none).
template <int Dim>
SolidCaseSetup<Dim> readSolidCase(const SolidCaseDictionaries& dicts, const Vec<Dim>& gravity = Vec<Dim>::Zero());

// Sets the int fields "material", "constraint" and "body" of the solid particles read from a time folder (int field
// "region"); regions of other kinds are not the solid's.
template <int Dim>
void assignRegions(const SolidCaseSetup<Dim>& setup, ParticleSet<Dim>& particles);

}  // namespace op
