#pragma once
// type fieldStatistics; fields (pressure velocity); kind fluid;
// Minimum, maximum and mean of particle fields (the magnitude of vectors and tensors) over one kind of particle,
// one file per field: postProcessing/<name>/<startTime>/<field>.dat with columns Time min max mean.
#include <cmath>
#include <limits>
#include <map>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
class FieldStatistics : public FunctionObject<ParticleSet<Dim>> {
public:
    FieldStatistics(const std::string& name, const Dictionary& dict, const Time& time)
        : FunctionObject<ParticleSet<Dim>>(name, dict, time),
          fields_(dict.get<std::vector<std::string>>("fields")),
          kind_(kindFromName(dict.getChoice("kind", {"fluid", "wall", "solid", "rigid"}, "fluid"))) {
        if (fields_.empty()) dict.failAt("fields", "list at least one field");
    }

    void execute(const Time& time, const ParticleSet<Dim>& ps) override {
        for (const auto& fieldName : fields_) {
            const Field* f = ps.findField(fieldName);
            if (!f) {
                std::string present;
                for (const auto& g : ps.fields()) present += " " + g.name;
                throw InputError("function object '" + this->name() + "': no particle field '" + fieldName +
                                 "'; the fields are:" + present);
            }
            double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
            const std::size_t b = ps.kindBegin(kind_), e = ps.kindEnd(kind_);
            for (std::size_t i = b; i < e; ++i) {
                double v = 0;
                if (f->nComp() == 1) v = (*f)(i);
                else {
                    for (int c = 0; c < f->nComp(); ++c) v += (*f)(i, c) * (*f)(i, c);
                    v = std::sqrt(v);
                }
                lo = std::min(lo, v), hi = std::max(hi, v), sum += v;
            }
            const double mean = e > b ? sum / static_cast<double>(e - b) : 0.0;
            if (e == b) lo = hi = 0;
            auto it = files_.find(fieldName);
            if (it == files_.end())
                it = files_.emplace(fieldName, OutputFile(this->caseDir(), this->name(), this->startTimeName(),
                                                          fieldName + ".dat", "Time\tmin\tmax\tmean")).first;
            it->second.row(time.value(), lo, hi, mean);
        }
    }

private:
    std::vector<std::string> fields_;
    ParticleKind kind_;
    std::map<std::string, OutputFile> files_;
};

}  // namespace op
