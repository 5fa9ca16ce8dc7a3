#include "studies/Study.hpp"

#include "core/AtomicFile.hpp"
#include "core/DictionaryEditor.hpp"
#include "core/FoamFile.hpp"
#include "studies/StudyDesign.hpp"

#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

/// `$NAME` and `${NAME}` of the environment expanded (OpenFOAM expands them in file names):
/// "$PERISLIDE_TUTORIALS/landslide/seismicSlope". An unset variable is an InputError at `where`.
std::string expandEnvironment(const std::string& text, const SourceLocation& where)
{
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] != '$') {
            out += text[i++];
            continue;
        }
        const bool braced = i + 1 < text.size() && text[i + 1] == '{';
        std::size_t start = i + (braced ? 2 : 1), end = start;
        while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
        const std::string name = text.substr(start, end - start);
        if (braced && (end >= text.size() || text[end] != '}')) throw InputError(where, "unclosed ${ in " + text);
        const char* value = std::getenv(name.c_str());
        if (name.empty() || !value)
            throw InputError(where, "$" + name + " in " + text + " is not set" +
                                        (name.rfind("PERISLIDE", 0) == 0 ? " ('source <PeriSlide>/etc/bashrc')" : ""));
        out += value;
        i = end + (braced ? 1 : 0);
    }
    return out;
}

/// A path of the study dictionary: environment variables expanded, relative to the study.
fs::path studyPath(const Dictionary& d, const std::string& key, const fs::path& root)
{
    fs::path p = expandEnvironment(d.get<std::string>(key), d.valueLocation(key));
    return p.is_relative() ? root / p : p;
}

/// The entries of `settings { name { file F; entry E; value V; } ... }`.
std::vector<EntryEdit> readSettings(const Dictionary& d, const fs::path& baseCase)
{
    std::vector<EntryEdit> edits;
    if (!d.found("settings")) return edits;
    const Dictionary& s = d.subDict("settings");
    for (const std::string& name : s.keys()) {
        if (!s.isDictionary(name))
            throw InputError(s.entry(name).where, "settings/" + name + ": expected { file F; entry E; value V; }");
        const Dictionary& e = s.subDict(name);
        EntryEdit edit{e.get<std::string>("file"), e.get<std::string>("entry"), ""};
        edit.value = valueText(e.entry("value").values);
        if (!fs::is_regular_file(baseCase / edit.file))
            throw InputError(e.valueLocation("file"), "settings/" + name + ": the base case has no file " + edit.file);
        edits.push_back(edit);
    }
    return edits;
}

/// Copy a case's inputs (as pdCloneCase does): system/, constant/ without what applications wrote,
/// the Allclean script; `allrun` becomes the copy's Allrun.
void copyCaseInputs(const fs::path& from, const fs::path& to, const fs::path& allrun)
{
    fs::create_directories(to);
    fs::copy(from / "system", to / "system", fs::copy_options::recursive);
    if (fs::is_directory(from / "constant")) {
        fs::copy(from / "constant", to / "constant", fs::copy_options::recursive);
        for (const char* written : {"particles", "groundMotion", "groundMotions"}) fs::remove_all(to / "constant" / written);
    }
    if (fs::exists(from / "Allclean")) fs::copy_file(from / "Allclean", to / "Allclean");
    fs::copy_file(allrun, to / "Allrun");
    fs::permissions(to / "Allrun", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

std::string inputsText(const StudyMemberSpec& m)
{
    std::ostringstream os;
    memberInputs(m).write(os);
    return os.str();
}

} // namespace

Study Study::read(const fs::path& root, const StudyCreateOptions& options, std::ostream& log)
{
    const fs::path dictFile = root / "system" / "studyDict";
    const Dictionary d = readDictionaryFile(dictFile);
    d.markUsed("FoamFile");
    Study s;
    s.root_ = fs::absolute(root);
    StudyManifest& m = s.manifest_;
    m.studyName = fs::absolute(root).lexically_normal().filename().string();
    if (m.studyName.empty()) m.studyName = fs::absolute(root).lexically_normal().parent_path().filename().string();
    m.baseCase = studyPath(d, "baseCase", s.root_);
    if (!fs::is_directory(m.baseCase / "system"))
        throw InputError(d.valueLocation("baseCase"), "the base case " + m.baseCase.string() + " is not a case (no system/)");
    m.baseCase = fs::weakly_canonical(fs::absolute(m.baseCase));
    log << "Base case " << m.baseCase.string() << "\n";
    s.allrun_ = m.baseCase / "Allrun";
    if (d.found("memberAllrun")) {
        s.allrun_ = studyPath(d, "memberAllrun", s.root_);
        if (!fs::is_regular_file(s.allrun_)) throw InputError(d.valueLocation("memberAllrun"), "no file " + s.allrun_.string());
    } else if (!fs::is_regular_file(s.allrun_)) {
        throw InputError(d.where(), "the base case has no Allrun; give memberAllrun");
    }
    m.keep = d.getWordOrDefault("keep", "summary", {"summary", "all"});
    const StudyDesign design = StudyDesign::read(d);
    m.design = design.name();

    std::vector<EntryEdit> settings = readSettings(d, m.baseCase);
    if (options.endTime) settings.push_back({"system/controlDict", "endTime", formatNumber(*options.endTime)});

    const StudyContext context{s.root_, m.baseCase, settings};
    std::vector<std::unique_ptr<StudyFactor>> factors;
    const Dictionary& fd = d.subDict("factors");
    for (const std::string& name : fd.keys()) {
        if (!fd.isDictionary(name)) throw InputError(fd.entry(name).where, "factors/" + name + ": expected a sub-dictionary with a type");
        if (folderSafeName(name) != name)
            throw InputError(fd.entry(name).where, "factor name '" + name + "': use letters, digits, '.', '-' or '+' only");
        factors.push_back(makeStudyFactor(name, fd.subDict(name), context));
        m.factorNames.push_back(name);
        if (factors.back()->numeric() && factors.back()->valueKind() == "value") m.numericFactors.push_back(name);
        log << "Factor " << name << ": " << factors.back()->levels().size() << " levels\n";
    }
    if (factors.empty()) throw InputError(fd.where(), "a study needs at least one factor");
    int groupFactor = -1;
    if (d.found("groupBy")) {
        m.groupBy = d.get<std::string>("groupBy");
        for (std::size_t f = 0; f < factors.size(); ++f)
            if (factors[f]->name() == m.groupBy) groupFactor = static_cast<int>(f);
        if (groupFactor < 0) {
            const std::string guess = closestMatch(m.groupBy, m.factorNames);
            throw InputError(d.valueLocation("groupBy"), "groupBy " + m.groupBy + " is not a factor of the study" +
                                                             (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
        }
    }
    if (d.found("collect")) d.subDict("collect").markAllUsed(); // read by pdStudy collect
    d.markUsed("collect");
    d.checkAllKeysUsed("pdStudy");

    std::vector<std::size_t> counts;
    for (const auto& f : factors) counts.push_back(f->levels().size());
    std::set<std::string> names;
    for (const auto& levels : design.combinations(counts)) {
        StudyMemberSpec member;
        member.index = m.members.size();
        member.edits = settings;
        for (std::size_t f = 0; f < factors.size(); ++f) {
            const FactorLevel& l = factors[f]->levels()[levels[f]];
            if (factors[f]->inMemberName()) member.name += (member.name.empty() ? "" : "_") + l.name;
            member.factors.emplace_back(factors[f]->name(), l.value);
            member.edits.insert(member.edits.end(), l.edits.begin(), l.edits.end());
            member.record.addSubDict(factors[f]->name(), l.record.clone());
            if (static_cast<int>(f) == groupFactor) member.group = l.group;
        }
        if (member.name.empty()) member.name = "member" + std::to_string(member.index);
        if (!names.insert(member.name).second)
            throw InputError(design.where, "two members are both named " + member.name +
                                               ": a factor left out of the names (inMemberName false) must vary with one that is in them");
        m.members.push_back(std::move(member));
    }
    log << m.members.size() << " members (design " << m.design << ")\n";
    return s;
}

std::size_t Study::createMembers(std::ostream& log) const
{
    const fs::path cases = root_ / "cases";
    fs::create_directories(cases);
    // Every member that exists is checked first, so that a refusal leaves the study as it was.
    std::set<std::string> known;
    for (const auto& m : manifest_.members) {
        known.insert(m.name);
        const fs::path dest = memberPath(root_, m.name);
        if (!fs::exists(dest)) continue;
        const fs::path stamp = dest / "system" / "studyMember";
        Dictionary written = fs::exists(stamp) ? readDictionaryFile(stamp) : Dictionary();
        written.remove("FoamFile"); // the stamp has a header; compare what follows it
        std::ostringstream os;
        written.write(os);
        if (os.str() != inputsText(m))
            throw Error("the member case " + dest.string() + " exists with other inputs than system/studyDict gives now (see its "
                        "system/studyMember); remove it (or the whole cases/ folder) to make it again");
    }
    std::size_t made = 0;
    for (const auto& m : manifest_.members) {
        const fs::path dest = memberPath(root_, m.name);
        if (fs::exists(dest)) continue;
        const fs::path tmp = cases / ("." + m.name + ".creating");
        fs::remove_all(tmp);
        copyCaseInputs(manifest_.baseCase, tmp, allrun_);
        for (const EntryEdit& e : m.edits) {
            try {
                addDictionaryEntry(tmp / e.file, e.entry, e.value);
            } catch (const Error& err) {
                fs::remove_all(tmp);
                throw Error("member " + m.name + ": cannot set " + e.entry + " of " + e.file + " to " + e.value + ": " + err.what());
            }
        }
        FoamFileHeader h;
        h.object = "studyMember";
        h.location = "system";
        writeDictionaryFile(tmp / "system" / "studyMember", memberInputs(m), h);
        fs::rename(tmp, dest);
        ++made;
        if (made % 20 == 0) log << "    " << made << " member cases made ..." << std::endl;
    }
    for (const auto& e : fs::directory_iterator(cases)) {
        const std::string name = e.path().filename().string();
        if (e.is_directory() && !known.count(name) && name.front() != '.')
            log << "    note: cases/" << name << " is not a member of the study as system/studyDict gives it now (left as it is)\n";
    }
    manifest_.write(root_);
    log << "Wrote " << StudyManifest::path(root_).string() << " (" << manifest_.members.size() << " members, " << made
        << " cases made, " << manifest_.members.size() - made << " there already)\n";
    return made;
}

} // namespace periSlide
