#pragma once
// Function objects: probes, forces, gauges, energies ... declared in controlDict's functions { } and run by the
// solver after each step. Each is one file that registers itself by its `type` name for the solver state it reads:
//
//   functions
//   {
//       stats { type fieldStatistics; fields (pressure velocity); writeControl timeStep; writeInterval 10; }
//   }
//
// State is what the solver hands over (a ParticleSet for the foundation's generic objects, a richer scene later).
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"
#include "core/selection/Registry.hpp"
#include "core/time/Time.hpp"
#include "functionObjects/ExecutionControl.hpp"

namespace op {

template <class State>
class FunctionObject {
public:
    FunctionObject(const std::string& name, const Dictionary& dict, const Time& time)
        : name_(name),
          control_(dict.found("executeControl") ? ExecutionControl(dict, "execute", ExecutionControl::Mode::timeStep)
                                                : ExecutionControl(dict, "write", ExecutionControl::Mode::timeStep)),
          log_(dict.getOrDefault<bool>("log", false)),
          caseDir_(time.caseDir()),
          startTimeName_(time.startTimeName()) {
        dict.markUsed("type");
        dict.markUsed("libs");
    }
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    // Called after every step: observe() always, then execute() when the object's control says so.
    void step(const Time& time, const State& state) {
        observe(time, state);
        if (control_.due(time)) execute(time, state);
    }
    // Also called once before the first step, so every series starts at the start time.
    virtual void start(const Time& time, const State& state) {
        observe(time, state);
        execute(time, state);
    }
    virtual void execute(const Time& time, const State& state) = 0;
    // For an object that must see every step whatever its write interval (a sensor's filter); nothing by default.
    virtual void observe(const Time&, const State&) {}

protected:
    bool log() const { return log_; }
    const std::filesystem::path& caseDir() const { return caseDir_; }
    const std::string& startTimeName() const { return startTimeName_; }

private:
    std::string name_;
    ExecutionControl control_;
    bool log_;
    std::filesystem::path caseDir_;
    std::string startTimeName_;
};

template <class State>
using FunctionObjectRegistry = Registry<FunctionObject<State>, const std::string&, const Dictionary&, const Time&>;

// The function objects of controlDict's functions { }, each selected by its `type`; every dictionary is checked
// for unknown keys when it is built, so a misspelled key stops the run before it starts.
template <class State>
class FunctionObjectList {
public:
    FunctionObjectList(const Time& time, bool enabled) : FunctionObjectList(time, time.functions(), enabled) {}
    // From another list of controlDict (fsiCoupled's solidFunctions).
    FunctionObjectList(const Time& time, const Dictionary& functions, bool enabled) {
        for (const auto& entry : functions.entries()) {
            if (!entry.isDict()) functions.failAt(entry.keyword(), "each function object is a dictionary { type ...; }");
            functions.markUsed(entry.keyword());
            const Dictionary& d = entry.dict();
            if (!enabled) continue;
            if (d.found("enabled") && !d.get<bool>("enabled")) continue;
            d.markUsed("enabled");
            objects_.push_back(FunctionObjectRegistry<State>::select(d, "type", entry.keyword(), d, time));
            d.checkUnused();
        }
    }
    void start(const Time& time, const State& state) {
        for (auto& f : objects_) f->start(time, state);
    }
    void step(const Time& time, const State& state) {
        for (auto& f : objects_) f->step(time, state);
    }
    std::size_t size() const { return objects_.size(); }

private:
    std::vector<std::unique_ptr<FunctionObject<State>>> objects_;
};

}  // namespace op
