// libFuzzer target: the OpenFOAM-syntax dictionary parser (core/Dictionary, core/Token). The input
// is a dictionary's text; it is parsed as a file is (includes relative to the fuzz folder) and as
// written (for core/DictionaryEditor), then every entry is looked up as each type the applications
// ask for, and what parsed is written and parsed again. Any exception other than periSlide::Error,
// and any sanitizer report, is a finding.

#include "FuzzInput.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <Eigen/Core>

#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace periSlide;

namespace {

template <class T> void tryGet(const Dictionary& d, const std::string& key)
{
    try {
        (void)d.get<T>(key);
    } catch (const Error&) {
    }
}

void lookUpEverything(const Dictionary& d, int depth)
{
    for (const auto& key : d.keys()) {
        if (d.isDictionary(key)) {
            if (depth < 8) lookUpEverything(d.subDict(key), depth + 1);
            continue;
        }
        tryGet<double>(d, key);
        tryGet<std::int64_t>(d, key);
        tryGet<int>(d, key);
        tryGet<unsigned>(d, key);
        tryGet<bool>(d, key);
        tryGet<std::string>(d, key);
        tryGet<std::vector<double>>(d, key);
        tryGet<std::vector<std::string>>(d, key);
        tryGet<Eigen::Vector2d>(d, key);
        tryGet<Eigen::Vector3d>(d, key);
        tryGet<Eigen::Matrix3d>(d, key);
        try {
            (void)d.valueLocation(key);
        } catch (const Error&) {
        }
    }
    (void)d.unusedEntries();
    try {
        d.checkAllKeysUsed("fuzzer");
    } catch (const Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::string file = (fuzz::input().dir() / "dict").string();
    try {
        Dictionary d = Dictionary::parse(text, file);
        lookUpEverything(d, 0);
        std::ostringstream os;
        d.write(os);
        // What the writer wrote must read back, and to the same values: written again, it is the
        // same text (a value that read back as another, e.g. `(3 { ... })` as the uniform list
        // 3{...}, would not be).
        std::ostringstream again;
        try {
            Dictionary::parse(os.str(), file).write(again);
        } catch (const Error& e) {
            std::fprintf(stderr, "written dictionary does not read back: %s\n---\n%s\n---\n", e.what(), os.str().c_str());
            std::abort();
        }
        if (again.str() != os.str()) {
            std::fprintf(stderr, "written dictionary reads back as another:\n---\n%s\n---\n%s\n---\n", os.str().c_str(),
                         again.str().c_str());
            std::abort();
        }
        (void)d.clone();
    } catch (const Error&) {
    }
    try {
        Dictionary w = Dictionary::parseAsWritten(text, file);
        (void)w.bodyExtent();
    } catch (const Error&) {
    }
    return 0;
}
