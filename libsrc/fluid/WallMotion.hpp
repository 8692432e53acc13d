#pragma once
// Prescribed motion of wall regions (wave-makers, moving boxes), from constant/wallMotion:
//
//   piston  { region paddle; type sinusoidal; amplitude (0.05 0); period 1.2; phase 0; rampTime 2.4; }
//   flap    { region flap;   type flap; hinge (0 0); angle 5; period 1.2; rampTime 2.4; }        // degrees, 2D
//   pushed  { region plate;  type table; file "constant/plateMotion.csv"; }                     // t dx dy [dz]
//   paddle  { region paddle; type regularWave; wavemaker piston; waveHeight 0.02; period 1; depth 0.3;
//             order 2; direction (1 0); phase 0; rampTime 2; }
//             a piston whose stroke comes from wave theory (waves/LinearWaveTheory.hpp): Biesel's first-order
//             transfer function for the target height and period in the still-water depth; with order 2 (the
//             default) a second-order stroke that leaves no free second harmonic: secondOrderTheory schaffer (the
//             complete theory, waves/SecondOrderWavemaker.hpp; the default) or madsen (its long-wave limit, Madsen
//             1971: within 3 % of it for kd < 0.5, a fifth of it and out of phase at kd 1.3);
//             gravity from constant/g; a height above Miche's breaking limit is refused.
//   flapper { region flap; type regularWave; wavemaker flap; hinge (0.1 0); waveHeight 0.02; period 1; depth 0.3;
//             direction (1 0); rampTime 2; }                                                           // 2D
//             a bottom-hinged flap (hinge on the floor, depth below the still-water level), Biesel's flap transfer
//             function for the stroke at the still-water level; order 2 (the default) adds the complete theory's
//             second-order stroke (secondOrderTheory schaffer, the only one for a flap).
//             (Validated in tutorials/deltaSphFluid/waveFlume: height along the flume, second harmonics, reflection.)
//   sea     { region paddle; type irregularWave; wavemaker piston; spectrum jonswap; significantWaveHeight 0.05;
//             peakPeriod 1.2; gamma 3.3; depth 0.4; frequencyRange (0.5 3); components 200; seed 1;
//             direction (1 0); rampTime 2.4; }
//             a linear irregular sea (waves/IrregularSea.hpp): equally spaced components over frequencyRange (in
//             multiples of 1/peakPeriod) with JONSWAP amplitudes scaled to Hs and seeded random phases; gamma 1 is
//             the Pierson-Moskowitz spectrum; each component's stroke from Biesel's piston transfer function.
//   group   { region paddle; type focusedWave; wavemaker piston; crestAmplitude 0.05; focusDistance 4;
//             focusTime 20; peakPeriod 1.2; gamma 3.3; depth 0.4; frequencyRange (0.5 3); components 200;
//             direction (1 0); }
//             a NewWave group whose linear crest of crestAmplitude is at focusDistance from the paddle at focusTime.
//             Both refuse a peak wave above Miche's breaking limit at the peak period.
//
// Active absorption (piston wave-makers: regularWave piston, irregularWave, focusedWave), in the paddle's entry:
//   activeAbsorption { gaugeDistance 0.05; driftTime 12; gain linear; }
// After every step the paddle reads the surface eta_m at gaugeDistance in front of its moving face (the waterGauges
// measurement, relative to the height read there at the start) and corrects its velocity by a linear absorption law
// (Schaffer & Klopman 2000, Coastal Eng. 40; DualSPHysics' AWAS-Zsurf is of the shallow-water kind):
//   U_c = -G (eta_m - eta_target) - X_c / driftTime,
// eta_target the law's own linear elevation at the gauge, X_c the accumulated correction (the drift term keeps the
// paddle from walking away; default 10 wave periods). The gain G: `gain shallowWater` is sqrt(g / d), exact for
// every frequency as kd -> 0 (and 17 % too strong at kd 1.3); `gain linear` (the default of a regularWave piston, the
// only paddle it applies to) is omega / (H/S)(kd) at the paddle's own period, the piston's transfer function, exact
// for a reflected wave of that period at any depth. |U_c| is held below the law's own largest speed. The
// correction moves the face with U_c over the next step (its acceleration is not added to the wall's). Its state is
// in <time>/uniform/wallMotion, so restarts stay exact.
//
// The position of a moving wall particle is its initial position moved by the law; its velocity and acceleration
// are the law's derivatives, so Adami's (g - a_w) term and the no-slip condition see the true wall motion. A smooth
// ramp 0.5 (1 - cos(pi t / rampTime)) starts the motion without a jolt.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"
#include "fluid/FluidFields.hpp"
#include "fluid/FluidScene.hpp"
#include "fluid/waves/IrregularSea.hpp"

namespace op {

// Displacement, velocity and acceleration of a point that started at x0, at time t.
template <int Dim>
class MotionLaw {
public:
    virtual ~MotionLaw() = default;
    virtual void evaluate(double t, const Vec<Dim>& x0, Vec<Dim>& x, Vec<Dim>& u, Vec<Dim>& a) const = 0;
    // An upper bound of the speed of any moved point over the run (for the neighbour-list skin).
    virtual double maxSpeed(const Vec<Dim>& farthestPoint) const = 0;
    // A wave-maker's target: the linear elevation its waves make at distance x in front of its rest face at time t,
    // and its still-water depth; NaN for a law that makes no waves (active absorption needs both).
    virtual double targetElevation(double /*t*/, double /*x*/) const { return std::nan(""); }
    virtual double stillWaterDepth() const { return std::nan(""); }
    // A regular-wave piston's linear absorption gain omega / (H/S)(kd) [1/s] at its own period (NaN otherwise).
    virtual double regularWaveAbsorptionGain() const { return std::nan(""); }
    // Does the law turn the region (a flap), or only move it along?
    virtual bool rotates() const { return false; }
};

class KeyReference;

// A translation law by name (sinusoidal or table), for a floating body's prescribed motion, its keys read through
// `keys` under `prefix` ("<body>/motion/": type, amplitude, period, phase, rampTime, file, as in constant/wallMotion);
// file paths relative to caseDir; loadFiles false reads a table's key without its file (a key reference's reader).
template <int Dim>
std::unique_ptr<MotionLaw<Dim>> makeTranslationLaw(const Dictionary& d, const std::filesystem::path& caseDir,
                                                   const KeyReference& keys, const std::string& prefix,
                                                   bool loadFiles = true);

// The linear components of an irregularWave or focusedWave entry (keys as above; gravity g), with a one-line
// description; for the paddle law and for tools that compare a run with its paddle's linear theory (waveComponents).
std::vector<waves::WaveComponent> spectralWaveComponents(const Dictionary& entry, double g,
                                                         std::string* description = nullptr);

template <int Dim>
class WallMotion {
public:
    WallMotion() = default;
    // Reads constant/wallMotion if it exists; region names resolve through constant/particles/particleInfo.
    WallMotion(const std::filesystem::path& caseDir, ParticleSet<Dim>& particles,
               const std::filesystem::path& restartFolder = {});

    bool empty() const { return laws_.empty(); }
    bool rotates() const {
        for (const auto& law : laws_)
            if (law->rotates()) return true;
        return false;
    }
    // Moves every wall particle of a moving region to its place at time t, with its velocity and acceleration.
    void apply(FluidFields<Dim>& f, const ParticleSet<Dim>& particles, double t) const;
    // Active absorption, after each step (the new time t): each absorbing paddle reads the surface in front of it
    // and sets its correction velocity for the next step (see the header comment).
    void absorb(const FluidScene<Dim>& scene, double t);
    // The absorbers' state for a restart (<time>/uniform/wallMotion), empty without absorbers, and its reading.
    std::string stateDictionary(const std::string& timeName) const;
    void readState(const std::filesystem::path& file);
    bool hasState() const { return !absorbers_.empty(); }
    // Does a law move wall region r?
    bool moves(int region) const {
        return region >= 0 && region < static_cast<int>(lawOfRegion_.size()) && lawOfRegion_[region] >= 0;
    }
    // The fastest wall point, for the neighbour-list skin.
    double maxSpeed() const { return maxSpeed_; }
    std::vector<std::string> describe() const { return names_; }

private:
    struct Absorber {
        std::string name;
        int law = -1;
        Vec<Dim> e = Vec<Dim>::Zero();        // the paddle's direction of motion
        Vec<Dim> lateral = Vec<Dim>::Zero();  // a point of the face's line, for the gauge's other coordinates
        double face = -INFINITY;              // the rest face's position along e
        double gaugeDistance = 0, driftTime = 0, depth = 0, g = 0, speedLimit = 0;
        double gain = 0;                      // U_c = -gain (eta_m - eta_target) - X_c / driftTime
        double stillWater = std::nan("");     // the surface height at the gauge at the start
        double time = 0, displacement = 0, velocity = 0;  // the correction: X_c(t) = displacement + velocity (t - time)
        double correction(double t) const { return displacement + velocity * (t - time); }
    };
    std::vector<Absorber> absorbers_;
    std::vector<int> absorberOfLaw_;  // law index -> absorber index, -1 without
    std::vector<std::unique_ptr<MotionLaw<Dim>>> laws_;
    std::vector<int> lawOfRegion_;  // region index -> law index, -1 for fixed regions
    std::vector<std::string> names_;
    double maxSpeed_ = 0;
};

extern template class WallMotion<2>;
extern template class WallMotion<3>;

}  // namespace op
