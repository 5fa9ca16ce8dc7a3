#include "peridynamics/ParticlePropertyFields.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

ParticleFields readParticlePropertyFields(const Case& c, const ConstitutiveModel& model, std::size_t nParticles, std::ostream& log)
{
    ParticleFields fields;
    const auto dir = c.timePath("0");
    for (const auto& name : model.particleFieldNames()) {
        const auto file = dir / name;
        if (!std::filesystem::exists(file)) {
            log << "    " << name << ": uniform, from constant/materialProperties (no 0/" << name << ")\n";
            continue;
        }
        auto values = readField<double>(file);
        if (values.size() != nParticles)
            throw IOError(file.string(), "holds " + std::to_string(values.size()) + " values for " + std::to_string(nParticles) +
                                             " particles (rerun setCohesionField after blockParticles)");
        double sum = 0, lo = values.front(), hi = values.front();
        for (double v : values) {
            if (!std::isfinite(v)) throw IOError(file.string(), "holds a value that is not a finite number");
            sum += v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        log << "    " << name << ": per particle, from " << file.string() << " (mean " << sum / values.size() << ", min " << lo
            << ", max " << hi << ")\n";
        fields[name] = std::move(values);
    }
    // Say so when 0/ holds a property field this model does not take (e.g. a cohesion field with
    // an elastic model), so that nobody believes it was used.
    if (std::filesystem::is_directory(dir)) {
        const auto taken = model.particleFieldNames();
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            const std::string name = entry.path().filename().string();
            if (!entry.is_regular_file() || std::find(taken.begin(), taken.end(), name) != taken.end()) continue;
            try {
                if (fieldClass(entry.path()) != "scalarField") continue;
            } catch (const Error&) {
                continue;
            }
            log << "    0/" << name << ": not a property the " << model.type() << " model takes per particle; ignored\n";
        }
    }
    return fields;
}

void applyParticlePropertyFields(const ParticleFields& fields, const ConstitutiveModel& model, const Families& families,
                                 std::size_t stride, std::vector<double>& internal)
{
    for (const auto& [name, values] : fields)
        for (std::size_t a = 0; a < families.nParticles(); ++a)
            for (std::int64_t b = families.offsets[a]; b < families.offsets[a + 1]; ++b)
                model.applyParticleField(name, values[a], InternalVariables{internal.data() + b, stride});
}

std::vector<double> averageInternalVariable(const std::string& name, const ConstitutiveModel& model, const Families& families,
                                            std::size_t stride, const std::vector<double>& internal,
                                            const std::vector<std::uint8_t>& intact)
{
    const auto names = model.internalVariableNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw Error("the material model has no internal variable '" + name + "'");
    const auto k = static_cast<std::size_t>(it - names.begin());
    std::vector<double> out(families.nParticles(), 0.0);
    for (std::size_t a = 0; a < out.size(); ++a) {
        double sum = 0;
        int n = 0;
        for (std::int64_t b = families.offsets[a]; b < families.offsets[a + 1]; ++b)
            if (intact[b]) {
                sum += internal[k * stride + b];
                ++n;
            }
        out[a] = n > 0 ? sum / n : 0.0;
    }
    return out;
}

} // namespace periSlide
