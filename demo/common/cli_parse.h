#pragma once
// The command-line plumbing gnomon-render and courtyard share (CLI11): run the parse, turn
// --help and CLI11's own errors into an exit request, and check each given flag's raw text so
// every message has the one shape "PROGRAM: FLAG VALUE: WHY".

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>

#include "gnomon/options.h"

namespace gnomon::demo {

/// Newlines to blanks, trailing blanks dropped: CLI11's messages may span lines.
std::string oneLine(std::string text);

/// What parsing asks of main(): nothing (run), or exit with a code and a text.
struct CliExit {
    bool exit = false;
    int exitCode = 0;      ///< 0 after --help, else the bad-input code
    std::string message;   ///< the stderr line (exitCode != 0)
    std::string helpText;  ///< after --help
};

/// app.parse(argc, argv); never throws.
CliExit parseCli(CLI::App& app, int argc, const char* const* argv, std::string_view program,
                 int badInputCode);

/// Converts the raw text of flags the user gave; each check returns "" or the error line, and
/// leaves the value untouched when the flag was not given.
class FlagReader {
public:
    FlagReader(const CLI::App& app, std::string_view program) : app_(app), program_(program) {}

    bool given(const char* flag) const { return app_.count(flag) > 0; }
    /// "PROGRAM: FLAG VALUE: WHY"
    std::string bad(std::string_view flag, std::string_view value, std::string_view why) const;

    /// A decimal integer in [lo, hi].
    std::string unsignedValue(const char* flag, const std::string& text, std::uint32_t lo,
                              std::uint32_t hi, std::uint32_t& value) const;
    /// A finite number; `positive`: > 0.
    std::string floatValue(const char* flag, const std::string& text, bool positive,
                           float& value) const;
    /// One of the names (the message lists them: "expected a, b or c").
    template <class T>
    std::string choice(const char* flag, const std::string& text,
                       std::initializer_list<std::pair<const char*, T>> names, T& value) const {
        if (!given(flag)) return {};
        std::string list;
        std::size_t i = 0;
        for (const auto& [name, v] : names) {
            if (text == name) {
                value = v;
                return {};
            }
            list += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + name;
            ++i;
        }
        return bad(flag, text, "expected " + list);
    }
    /// --shadows off | hard | soft (CONTRACT.md).
    std::string shadowMode(const char* flag, const std::string& text,
                           gnomon::ShadowMode& value) const;

private:
    const CLI::App& app_;
    std::string program_;
};

/// "off", "hard" or "soft".
const char* shadowModeName(gnomon::ShadowMode mode);

}  // namespace gnomon::demo
