#pragma once
// The message of the error that reading `text` as constant/peridynamicProperties throws (empty
// when it reads without one), for the tests of the keys' checks.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "peridynamics/PeridynamicProperties.hpp"

#include <string>

namespace periSlide::test {

inline std::string peridynamicPropertiesError(const std::string& text, double dx = 0.1)
{
    try {
        PeridynamicProperties::read(Dictionary::parse(text, "constant/peridynamicProperties"), dx);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

} // namespace periSlide::test
