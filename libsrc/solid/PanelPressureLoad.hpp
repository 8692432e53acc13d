#pragma once
// A pressure given on a body's contour as a time series, put on a 2D solid's surface (constant/solidProperties):
//
//   loads
//   {
//       vortex
//       {
//           type          panelPressure;
//           file          "../vortex/postProcessing/pressure/0/panelPressure.dat";   // relative to the case
//           regions       (plate);     // the solid regions it loads (default: all)
//           origin        (0 0);       // the body's centre in the solid's coordinates [m] (default (0 0))
//           time          5.3;         // hold the record's load at this instant (a quasi-static analysis);
//                                      // absent: the load follows the solid's clock
//           ramp          0.2;         // [s] the load grows as (1 - cos(pi t / ramp)) / 2 (default 0: at once)
//           frameInertia  yes;         // the solid is held in the body's frame: each loaded particle also feels
//                                      // -m a_b, the frame's inertia (default yes)
//       }
//   }
//
// The file is vortexPlate's panelPressure function object's (libsrc/vortex/functionObjects/PanelPressure.hpp): the
// panels (midpoint, outward normal, length) in the body's frame, then rows of time, the body's acceleration and p
// on each panel. The solid's particles within one spacing of the contour (their reference positions, x minus the
// displacement) carry the load: each takes the nearest point of the contour, and the contour is shared among them
// by the midpoints between neighbours along it, so every panel's force -p n l reaches the solid whole, whatever the
// panels' and particles' spacings. The particles must go round the whole contour (a gap of more than three
// spacings is refused). The load keeps its reference direction (small deflections: the one-way transfer of the
// fluid-force equivalent).
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/Vector.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

class PanelPressureLoad {
public:
    // What one entry of loads { } says, read through solidPropertiesKeys() (panelPressureLoadKeys(), -doc
    // solidProperties); the record itself is read by the constructor.
    struct Settings {
        std::string file;
        std::vector<std::string> regions;  // empty: all
        Vec<2> origin = Vec<2>::Zero();
        bool held = false, frameInertia = true;
        double time = 0, ramp = 0;
    };
    static Settings readSettings(const Dictionary& dict);

    // dict: one entry of loads { }; caseDir resolves `file`; regionNames: the solid's regions by index.
    PanelPressureLoad(const std::string& name, const Dictionary& dict, const std::filesystem::path& caseDir,
                      const std::vector<std::string>& regionNames);

    const std::string& name() const { return name_; }
    // Finds the loaded particles and their share of the contour (from reference positions; also after a restart).
    void attach(const ParticleSet<2>& particles, double dx);
    // Adds this load at the solid's time t to the field externalForce (which must exist).
    void addTo(double t, ParticleSet<2>& particles) const;
    std::size_t loadedParticles() const { return loaded_.size(); }
    void describe(std::ostream& os) const;

private:
    struct Sample {
        double weight = 0;  // of the record row `row` (and 1 - weight of row + 1)
        std::size_t row = 0;
    };
    Sample sampleAt(double t) const;  // the record's instant for solid time t
    double rampFactor(double t) const;

    std::string name_;
    std::filesystem::path file_;
    std::vector<int> regions_;  // loaded region indices (empty: all)
    Settings settings_;         // as read (origin, time held, ramp, frame inertia)
    bool inRegions(int region) const;
    // the contour, chained: midpoint, normal, length per panel
    std::vector<Vec<2>> midpoint_, normal_;
    std::vector<double> length_;
    // the record: times, body accelerations, pressures (panels per row)
    std::vector<double> times_;
    std::vector<Vec<2>> acceleration_;
    std::vector<double> pressure_;
    // per loaded particle (by id): its share of each panel it covers, CSR
    std::unordered_map<std::int64_t, std::size_t> loaded_;
    std::vector<std::size_t> shareStart_, sharePanel_;
    std::vector<double> shareLength_;
};

}  // namespace op
