#pragma once
// Runs a program with arguments, capturing stdout, stderr and the exit status (test helper).

#include <filesystem>
#include <string>
#include <vector>

namespace gnomon::demo::test {

struct ProcessResult {
    int exitStatus = -1;  ///< the program's exit status; -1 if it did not exit normally
    int signal = 0;       ///< the signal that ended it, if any
    std::string out, err;
    /// Lines of stderr (without the newline).
    std::vector<std::string> errLines() const;
    /// Lines of stdout.
    std::vector<std::string> outLines() const;
};

/// Runs `program` with `args` (argv[0] is added), capturing both streams into files in
/// `scratchDir`. Never throws on a failing program; throws if it cannot be started.
ProcessResult runProcess(const std::filesystem::path& program, const std::vector<std::string>& args,
                         const std::filesystem::path& scratchDir);

}  // namespace gnomon::demo::test
