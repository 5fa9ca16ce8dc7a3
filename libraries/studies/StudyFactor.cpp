#include "studies/StudyFactor.hpp"

#include "core/DictionaryEditor.hpp" // writeValues

#include <cctype>
#include <charconv>
#include <sstream>

namespace periSlide {

StudyFactor::StudyFactor(const std::string& name, const Dictionary& dict) : name_(name)
{
    dict.markUsed("type");
    inMemberName_ = dict.getOrDefault<bool>("inMemberName", true);
}

bool StudyFactor::numeric() const
{
    for (const auto& l : levels_) {
        double x = 0;
        const auto* end = l.value.data() + l.value.size();
        const auto r = std::from_chars(l.value.data(), end, x);
        if (r.ec != std::errc() || r.ptr != end) return false;
    }
    return !levels_.empty();
}

std::unique_ptr<StudyFactor> makeStudyFactor(const std::string& name, const Dictionary& dict, const StudyContext& context)
{
    const std::string type = dict.get<std::string>("type");
    return StudyFactorRegistry::create(type, dict.valueLocation("type"), "study factor type (factors/" + name + "/type)", name,
                                       dict, context);
}

std::string folderSafeName(const std::string& text)
{
    std::string out;
    for (const unsigned char c : text) out += (std::isalnum(c) || c == '.' || c == '-' || c == '+') ? static_cast<char>(c) : '_';
    return out;
}

std::string valueText(const Value& v)
{
    std::ostringstream os;
    writeValue(os, v);
    return os.str();
}

std::string valueText(const std::vector<Value>& values)
{
    std::ostringstream os;
    writeValues(os, values);
    return os.str();
}

} // namespace periSlide
