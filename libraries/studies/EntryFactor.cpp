// Factor `entry`: one entry of the base case's dictionaries takes each value of a list.
//
//     PGA
//     {
//         type    entry;
//         file    "system/prepareGroundMotionDict";   // relative to the case
//         entry   processing/targetPGA;               // a key path through sub-dictionaries (it must be there,
//                                                     // or be made, or its sub-dictionary, by a setting of the study)
//         values  (0.2 0.3 0.4 0.5);
//         // inMemberName false;    // leave it out of the member names (e.g. zipped with another)
//     }

#include "core/DictionaryEditor.hpp"
#include "studies/StudyFactor.hpp"

namespace periSlide {

namespace {

/// Whether a setting of `file` creates `entry` itself, or the sub-dictionary that holds it (for a/b/c:
/// a setting a/b/x).
bool createdBySettings(const std::vector<EntryEdit>& settings, const std::string& file, const std::string& entry)
{
    const auto slash = entry.rfind('/');
    const std::string parent = slash == std::string::npos ? std::string() : entry.substr(0, slash + 1);
    for (const EntryEdit& e : settings) {
        if (e.file != file) continue;
        if (e.entry == entry) return true; // the setting adds the entry itself, the factor varies it
        if (!parent.empty() && e.entry.compare(0, parent.size(), parent) == 0) return true;
    }
    return false;
}

class EntryFactor : public StudyFactor {
public:
    EntryFactor(const std::string& name, const Dictionary& d, const StudyContext& context) : StudyFactor(name, d)
    {
        const std::string file = d.get<std::string>("file");
        const std::string entry = d.get<std::string>("entry");
        if (!std::filesystem::is_regular_file(context.baseCase / file))
            throw InputError(d.valueLocation("file"), "factor " + name + ": the base case " + context.baseCase.string() +
                                                          " has no file " + file);
        // The entry must be there, or lie in a sub-dictionary that the study's settings create
        // (bondFailure/energyReleaseRate beside a setting bondFailure/type): a factor that
        // created a mistyped key in every member would change nothing and say nothing.
        if (!createdBySettings(context.settings, file, entry)) {
            try {
                entryAtPath(Dictionary::readFile(context.baseCase / file), entry);
            } catch (const Error& e) {
                throw InputError(d.valueLocation("entry"), "factor " + name + ": " + e.what() +
                                                               " (nor does a setting of the study create its sub-dictionary)");
            }
        }
        const Entry& values = d.entry("values");
        if (values.values.size() != 1 || !values.values[0].isList() || values.values[0].items.empty())
            throw InputError(values.where, "factor " + name + ": values must be a non-empty list, e.g. values (0.2 0.3);");
        for (const Value& v : values.values[0].items) {
            FactorLevel l;
            l.value = valueText(v);
            l.name = folderSafeName(name + l.value);
            l.group = l.name;
            l.edits.push_back({file, entry, l.value});
            l.record.set("file", Value::string(file));
            l.record.set("entry", Value::string(entry));
            l.record.set("value", v.clone());
            levels_.push_back(std::move(l));
        }
    }
};

const bool registered = StudyFactorRegistry::add(
    "entry", "one dictionary entry of the base case takes each value of a list",
    [](const std::string& name, const Dictionary& d, const StudyContext& c) { return std::make_unique<EntryFactor>(name, d, c); });

} // namespace

} // namespace periSlide
