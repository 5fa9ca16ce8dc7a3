#include "studies/StudyManifest.hpp"

#include "core/FoamFile.hpp"
#include "core/Version.hpp"

namespace periSlide {

namespace {

Value editValue(const EntryEdit& e)
{
    return Value::list({Value::string(e.file), Value::string(e.entry), Value::string(e.value)});
}

std::vector<Value> words(const std::vector<std::string>& xs)
{
    std::vector<Value> out;
    for (const auto& x : xs) out.push_back(Value::word(x));
    return out;
}

} // namespace

Dictionary memberInputs(const StudyMemberSpec& m)
{
    Dictionary d;
    d.set("name", Value::string(m.name));
    d.set("group", Value::string(m.group));
    Dictionary factors;
    for (const auto& [f, v] : m.factors) factors.set(f, Value::string(v));
    d.addSubDict("factors", std::move(factors));
    std::vector<Value> edits;
    for (const auto& e : m.edits) edits.push_back(editValue(e));
    d.set("edits", Value::list(std::move(edits)));
    d.addSubDict("inputs", m.record.clone());
    return d;
}

void StudyManifest::write(const std::filesystem::path& root) const
{
    Dictionary d;
    d.set("study", Value::string(studyName));
    d.set("version", Value::string(versionString()));
    d.set("baseCase", Value::string(baseCase.string()));
    d.set("design", Value::word(design));
    d.set("groupBy", Value::string(groupBy));
    d.set("keep", Value::word(keep));
    d.set("factors", Value::list(words(factorNames)));
    d.set("numericFactors", Value::list(words(numericFactors)));
    d.setValue("nMembers", static_cast<std::int64_t>(members.size()));
    Dictionary all;
    for (const auto& m : members) {
        Dictionary md;
        md.setValue("index", static_cast<std::int64_t>(m.index));
        const Dictionary inputs = memberInputs(m);
        for (const Entry& e : inputs.entries())
            if (e.key != "name") e.isDictionary() ? (void)md.addSubDict(e.key, e.dict->clone()) : md.set(e.key, e.values);
        all.addSubDict(m.name, std::move(md));
    }
    d.addSubDict("members", std::move(all));
    FoamFileHeader h;
    h.object = "studyManifest";
    writeDictionaryFile(path(root), d, h);
}

StudyManifest StudyManifest::read(const std::filesystem::path& root)
{
    const auto file = path(root);
    if (!std::filesystem::exists(file))
        throw Error("no " + file.string() + ": make the study's members first (pdStudy -case " + root.string() + " create)");
    const Dictionary d = readDictionaryFile(file);
    StudyManifest s;
    s.studyName = d.get<std::string>("study");
    s.baseCase = d.get<std::string>("baseCase");
    s.design = d.get<std::string>("design");
    s.groupBy = d.get<std::string>("groupBy");
    s.keep = d.get<std::string>("keep");
    s.factorNames = d.get<std::vector<std::string>>("factors");
    s.numericFactors = d.get<std::vector<std::string>>("numericFactors");
    const Dictionary& all = d.subDict("members");
    for (const std::string& name : all.subDictKeys()) {
        const Dictionary& md = all.subDict(name);
        StudyMemberSpec m;
        m.name = name;
        m.index = md.get<std::size_t>("index");
        m.group = md.get<std::string>("group");
        const Dictionary& f = md.subDict("factors");
        for (const std::string& k : f.keys()) m.factors.emplace_back(k, f.get<std::string>(k));
        for (const auto& e : md.get<std::vector<std::vector<std::string>>>("edits")) {
            if (e.size() != 3) throw InputError(md.valueLocation("edits"), "an edit is (file entry value)");
            m.edits.push_back({e[0], e[1], e[2]});
        }
        m.record = md.subDict("inputs").clone();
        if (m.index != s.members.size())
            throw InputError(md.valueLocation("index"), "member " + name + " has index " + std::to_string(m.index) + ", expected " +
                                                            std::to_string(s.members.size()) + " (the manifest lists them in order)");
        s.members.push_back(std::move(m));
    }
    return s;
}

const StudyMemberSpec& StudyManifest::member(const std::string& name) const
{
    for (const auto& m : members)
        if (m.name == name) return m;
    std::vector<std::string> names;
    for (const auto& m : members) names.push_back(m.name);
    std::string msg = "the study has no member '" + name + "'";
    const std::string guess = closestMatch(name, names);
    if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
    else if (!names.empty()) msg += " (its members are " + names.front() + " ... " + names.back() + ")";
    throw Error(msg);
}

} // namespace periSlide
