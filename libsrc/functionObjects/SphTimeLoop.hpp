#pragma once
// The time loop every SPH solver's main runs (deltaSphFluid, sphSolidFoam, fsiCoupled), once the case is read
// and the solver built:
//   describe the solver; print the stable time step at the start; stop there with -dryRun (nothing written);
//   start the function objects; then each step: dt (the solver's stable step with adjustTimeStep, else deltaT; a
//   stable step collapsing under minDeltaTRatio of the first stops the run: StepCollapseGuard.hpp),
//   advance, the Courant numbers (if the solver reports them), the function objects, a write at write times, the
//   progress line; at the end (endTime, or N steps with -steps N) the throughput line.
// A solver provides
//   void describe(std::ostream&) const;
//   double stableDeltaT(double maxCo) const;
//   void advance(double dt, double t0, double t1);       // from t0 to t1, the time Time holds after the step
//   const Scene& scene() const;                          // the function objects' view (Scene.particles written)
//   std::size_t particleCount() const;
//   std::map<std::string, std::string> prepareWrite(const std::string& timeName);
//       // readies the particles for a write (a solver that reorders them does it here, so a restart continues in
//       // the same order) and returns the <time>/uniform/<name> files a restart needs
// and optionally
//   StepStatistics statistics(double dt) const;          // courantMean, courantMax: printed each step
//   std::string throughputDetail(double particleStepsPerSecond) const;   // appended to the throughput line
//   std::string startStepDetail(double dt) const;                        // appended to the start step's line
//   const SolidScene& solidScene() const;                                // the solid's, for controlDict's
//                                                                        // solidFunctions (fsiCoupled)
//   std::vector<const ParticleSet<Dim>*> writtenSets() const;            // the sets written, when the solver keeps
//                                                                        // more than the scene's (fsiCoupled)
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <type_traits>

#include "core/Error.hpp"
#include "core/app/CommandLine.hpp"
#include "core/app/Log.hpp"
#include "core/app/StepLimit.hpp"
#include "core/time/Time.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/StepCollapseGuard.hpp"
#include "io/case/CaseWriter.hpp"

namespace op {

template <int Dim, class Solver>
int runSphTimeLoop(const CommandLine& cmd, Time& time, Solver& solver) {
    const long maxSteps = stepLimit(cmd);
    using Scene = std::remove_cvref_t<decltype(solver.scene())>;
    solver.describe(std::cout);
    FunctionObjectList<Scene> functions(time, cmd.functionObjects());
    // A solver with a solid beside its fluid (fsiCoupled) runs controlDict's solidFunctions on the solid's scene.
    auto solidFunctions = [&] {
        if constexpr (requires { solver.solidScene(); }) {
            using SolidSceneType = std::remove_cvref_t<decltype(solver.solidScene())>;
            return FunctionObjectList<SolidSceneType>(time, time.functions("solidFunctions"), cmd.functionObjects());
        } else {
            if (!time.functions("solidFunctions").entries().empty())
                throw InputError("system/controlDict: solidFunctions: this solver has no solid beside its fluid; "
                                 "put its function objects in functions { }");
            return 0;
        }
    }();
    const auto& controls = time.controls();
    const double startDt = solver.stableDeltaT(controls.maxCo);
    std::cout << "Time step limits at the start: stable dt " << startDt << " s"
              << (controls.adjustTimeStep ? " (adjustable, maxCo " : " (fixed deltaT ")
              << (controls.adjustTimeStep ? controls.maxCo : controls.deltaT) << ")";
    if constexpr (requires { solver.startStepDetail(1.0); })
        std::cout << solver.startStepDetail(controls.adjustTimeStep ? startDt : controls.deltaT);
    std::cout << "\n";
    if (cmd.dryRun()) {
        std::cout << "\nDry run: every dictionary read and checked; nothing written\n\nEnd\n";
        return 0;
    }
    CaseWriter<Dim> writer(time);
    functions.start(time, solver.scene());
    if constexpr (requires { solver.solidScene(); }) solidFunctions.start(time, solver.solidScene());

    std::cout << "\nStarting time loop\n\n";
    RunMonitor monitor(std::cout, time.startTime(), time.endTime(), 10.0, controls.log);
    StepCollapseGuard guard(controls.adjustTimeStep ? controls.minDeltaTRatio : 0.0);
    while (time.run()) {
        if (controls.adjustTimeStep) {
            const double stable = solver.stableDeltaT(controls.maxCo);
            guard.check(stable, time.value());
            time.setDeltaT(stable);
        } else {
            time.setDeltaT(controls.deltaT);
        }
        const double t0 = time.value();
        ++time;
        monitor.timeStep(time.value(), time.deltaT(), controls.adjustTimeStep);
        solver.advance(time.deltaT(), t0, time.value());
        if constexpr (requires { solver.statistics(1.0).courantMax; }) {
            const auto s = solver.statistics(time.deltaT());
            monitor.courant(s.courantMean, s.courantMax);
        }
        functions.step(time, solver.scene());
        if constexpr (requires { solver.solidScene(); }) solidFunctions.step(time, solver.solidScene());
        if (time.writeTime()) {
            const auto uniform = solver.prepareWrite(time.timeName());
            if constexpr (requires { solver.writtenSets(); })
                writer.write(time, solver.writtenSets(), uniform);
            else
                writer.write(time, solver.scene().particles, uniform);
        }
        monitor.endStep(time.value(), solver.particleCount(), time.elapsedCpuTime(), time.elapsedClockTime());
        if (maxSteps > 0 && monitor.steps() >= maxSteps) {
            std::cout << "Stopped after " << maxSteps << " steps (-steps)\n";
            break;
        }
    }
    monitor.closeSteps();
    std::cout << "Steps: " << monitor.steps() << ", particle-steps/s: " << monitor.particleStepsPerSecond();
    if constexpr (requires { solver.throughputDetail(1.0); })
        std::cout << solver.throughputDetail(monitor.particleStepsPerSecond());
    std::cout << "\n";
    monitor.end();
    return 0;
}

}  // namespace op
