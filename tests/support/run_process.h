// Running the real phonglab binary from a test and capturing what it says.
#pragma once

#include <string>
#include <vector>

namespace phonglab::test {

struct ProcessResult {
    int exitCode = -1;  // -1 if it did not exit normally
    std::string out;
    std::string err;
};

// Runs `program args...` with extra environment entries ("NAME=value") and waits for it.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::vector<std::string>& extraEnv = {});

// Runs the phonglab binary built alongside the tests.
ProcessResult runPhonglab(const std::vector<std::string>& args,
                          const std::vector<std::string>& extraEnv = {});

}  // namespace phonglab::test
