#pragma once
// type solidBodyMotion;   bodies (pontoon);   (optional: default every body)
// A deformable body's rigid motion, as a naval architect reads it (surge, heave, pitch): for each body, its mass
// centre and the rotation that best maps the particles' initial positions (position - displacement) about the
// initial mass centre onto their positions about the current one (least squares, mass-weighted: Kabsch's
// rotation; exact for a rigid motion, the mean rotation of a deforming body).
// postProcessing/<name>/<startTime>/motion.dat: Time[s], then per body <body>_x[m] <body>_y[m] [<body>_z[m]] and
// in 2D <body>_angle[rad] (anticlockwise), in 3D the rotation vector <body>_rx[rad] <body>_ry[rad] <body>_rz[rad].
#include <optional>
#include <string>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
struct RigidMotionFit {
    Vec<Dim> centre = Vec<Dim>::Zero();
    Vec<Dim> rotation = Vec<Dim>::Zero();  // 2D: the angle in rotation[0]; 3D: the rotation vector
};

// The fit for the particles of body b (int field body).
template <int Dim>
RigidMotionFit<Dim> fitRigidMotion(const ParticleSet<Dim>& particles, int body);

template <int Dim>
class SolidBodyMotion : public FunctionObject<SolidScene<Dim>> {
public:
    SolidBodyMotion(const std::string& name, const Dictionary& dict, const Time& time);
    void start(const Time& time, const SolidScene<Dim>& scene) override;
    void execute(const Time& time, const SolidScene<Dim>& scene) override;

private:
    std::string fileName_;
    std::vector<std::string> names_;
    std::vector<int> bodies_;
    std::optional<OutputFile> file_;
};

extern template class SolidBodyMotion<2>;
extern template class SolidBodyMotion<3>;

}  // namespace op
