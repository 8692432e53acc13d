#pragma once
// A function object's key reference: its keys described beside the code that reads them (`<application> -doc
// functionObject/<type>`, etc/caseDicts/annotated/functionObject.<type>: an entry to copy into controlDict's
// functions { }), with the keys every function object takes. The reference's reader builds the object from each
// entry as the solver does, so the completeness test (test/unit/reference) sees the keys its constructor asks for.
//
//   const KeyReference& probesKeys() {   // in Probes.cpp
//       static const KeyReference& r = addFunctionObjectKeys("probes", "...", {"deltaSphFluid", "fsiCoupled"},
//           {{.name = "<name>/fields", ...}}, constructs<Probes<2>>());
//       return r;
//   }
//   fields_ = probesKeys().get<std::vector<std::string>>(dict, "<name>/fields");
#include <functional>
#include <string>
#include <vector>

#include "core/dictionary/KeyReference.hpp"
#include "core/time/Time.hpp"

namespace op {

// The keys every function object takes under "<name>/": writeControl, writeInterval, executeControl,
// executeInterval, timeStart, timeEnd (ExecutionControl.cpp), log, enabled and libs (FunctionObject.hpp).
std::vector<KeyDescription> functionObjectControlKeys();

// A sensor's low-pass filter (SensorFilter.cpp) as a sub-dictionary `prefix` ("<name>/sensorFilter").
std::vector<KeyDescription> sensorFilterKeys(const std::string& prefix);

// Builds one function object from its dictionary (for the reference's reader).
using FunctionObjectConstructor = std::function<void(const std::string& name, const Dictionary&, const Time&)>;

template <class Object>
FunctionObjectConstructor constructs() {
    return [](const std::string& name, const Dictionary& d, const Time& time) { Object object(name, d, time); };
}

// Registers the reference "<family>/<type>": "<name>" (the entry), "<name>/type", the control keys, then `own`
// (named "<name>/<key>"). family: functionObject (the fluid's and the vortex method's, in controlDict's
// functions { }) or solidFunctionObject (the solid's: functions { } of sphSolidFoam, solidFunctions { } of
// fsiCoupled; the two families share type names such as energyBudget).
const KeyReference& addFunctionObjectKeys(const std::string& type, const std::string& summary,
                                          std::vector<std::string> usedBy, std::vector<KeyDescription> own,
                                          FunctionObjectConstructor construct,
                                          const std::string& family = "functionObject");

}  // namespace op
