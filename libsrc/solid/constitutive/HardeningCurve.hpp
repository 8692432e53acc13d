#pragma once
// Multi-linear isotropic hardening in the form of the seed's Table 2: rows (stress, hardening rate H'), meaning that
// from that stress on, up to the next row's stress, the yield stress grows with the equivalent plastic strain at the
// rate H' = d sigma_y / d epsbar_p. The first row's stress is the initial yield stress. A single row is linear
// hardening (Table 1). In uniaxial stress the tangent of the stress-strain curve is then E H' / (E + H').
#include <vector>

#include "core/dictionary/Dictionary.hpp"

namespace op {

class HardeningCurve {
public:
    struct Row {
        double stress;  // start of the segment [Pa]
        double rate;    // H' on the segment [Pa]
    };
    struct Segment {
        double yieldStress;  // at the start of the segment
        double rate;         // H'
        double strainBegin;  // equivalent plastic strain at the start
        double strainEnd;    // ... at the end (infinite for the last)
    };

    explicit HardeningCurve(std::vector<Row> rows);
    // Reads `key` as a list of (stress rate) pairs, checking the table; errors name file, line and key.
    static HardeningCurve read(const Dictionary& dict, const std::string& key);

    double initialYieldStress() const { return rows_.front().stress; }
    double yieldStress(double plasticStrain) const;
    // The segment holding this plastic strain; at a breakpoint, the segment that starts there.
    const Segment& segment(double plasticStrain) const;
    const std::vector<Segment>& segments() const { return segments_; }
    const std::vector<Row>& rows() const { return rows_; }

private:
    std::vector<Row> rows_;
    std::vector<Segment> segments_;
};

}  // namespace op
