// Exit codes of kao's programs: 0 done, 1 something failed while working (a frame, a file
// write), 2 bad input (InputError), each failure one line on stderr prefixed by the program.
#pragma once
#include "base/error.h"
#include <iostream>

namespace kao {

template <class Body>
int run_with_exit_codes(const char* program, Body body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::cerr << program << ": " << e.what() << std::endl;
        return 2;
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << std::endl;
        return 1;
    }
}

}  // namespace kao
