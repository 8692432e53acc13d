#pragma once
// Mooring lines on a deformable solid (constant/solidProperties):
//
//   moorings
//   {
//       left  { type catenary; anchor (-2 0); fairlead (-0.25 0.45); length 2.4; weight 2; EA 1e5; radius 0.03; }
//       right { type linearSpring; anchor (2 0); fairlead (0.25 0.45); stiffness 50; radius 0.03; }
//   }
//   the line's keys: fluid/rigid/MooringLine.hpp (the models of the rigid bodies' lines, not a second copy);
//   radius  [m] the line holds the solid particles within this distance of `fairlead` at the start (default: the
//           nearest particle only); each line holds its own particles (int field mooringLine, -1 for none)
//
// The line sees its particles' mass centre and mean velocity as the fairlead's position and velocity, and its force
// is shared among them by mass, so it accelerates them alike (it does not tear the particles it holds apart; a
// radius of about a spacing spreads a large tension over a few particles). The force is evaluated with the
// solid's other loads at each of its steps, and its work enters the solid's external work. A catenary line starts
// its Newton solve from the same geometric estimate at every evaluation, so a restart continues bit for bit; a
// linear spring's default rest length is the dictionary's |fairlead - anchor| (a restart reads the same), so give
// the fairlead at the held particles' mass centre for a line that starts unstretched.
#include <string>
#include <vector>

#include "fluid/rigid/MooringLine.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
struct SolidMooring {
    std::string name;
    MooringLine<Dim> line;
    double radius = 0;  // 0: the nearest particle
    // From the last evaluation: the force on the solid, the tension, and the fairlead (the particles' mass centre).
    Vec<Dim> force = Vec<Dim>::Zero(), fairlead = Vec<Dim>::Zero(), velocity = Vec<Dim>::Zero();
    double tension = 0, mass = 0;
};

// Reads moorings { } of constant/solidProperties (nothing when absent).
template <int Dim>
std::vector<SolidMooring<Dim>> readSolidMoorings(const Dictionary& solidProperties, const Vec<Dim>& gravity);

// Marks each line's particles in the int field mooringLine (a fresh start; a restart keeps the written field).
// Fails, naming the line, when a line holds no free particle or two lines share one.
template <int Dim>
void attachSolidMoorings(const std::vector<SolidMooring<Dim>>& moorings, ParticleSet<Dim>& particles);

// Evaluates every line at the particles' state: its fairlead, force and tension.
template <int Dim>
void evaluateSolidMoorings(std::vector<SolidMooring<Dim>>& moorings, const ParticleSet<Dim>& particles);

// Evaluates every line at the particles' state and adds its share of the force to each held particle's
// acceleration (field acceleration).
template <int Dim>
void applySolidMoorings(std::vector<SolidMooring<Dim>>& moorings, ParticleSet<Dim>& particles);

}  // namespace op
