#pragma once
// The message of the InputError that `f` throws, for tests of error messages (fails the test if
// `f` throws none, and marks an Error that is not an InputError).

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace periSlide::test {

template <class F> std::string errorOf(F&& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const Error& e) {
        return std::string("(Error, not InputError) ") + e.what();
    }
    ADD_FAILURE() << "no error was thrown";
    return {};
}

} // namespace periSlide::test
