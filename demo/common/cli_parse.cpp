#include "cli_parse.h"

#include <exception>

#include "number_parse.h"

namespace gnomon::demo {

std::string oneLine(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text;
}

CliExit parseCli(CLI::App& app, int argc, const char* const* argv, std::string_view program,
                 int badInputCode) {
    CliExit outcome;
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        outcome.exit = true;
        outcome.exitCode = 0;
        outcome.helpText = app.help();
    } catch (const std::exception& e) {  // CLI11's parse errors and anything else
        outcome.exit = true;
        outcome.exitCode = badInputCode;
        outcome.message = oneLine(std::string(program) + ": " + e.what());
    }
    return outcome;
}

std::string FlagReader::bad(std::string_view flag, std::string_view value,
                            std::string_view why) const {
    return program_ + ": " + std::string(flag) + " " + std::string(value) + ": " + std::string(why);
}

std::string FlagReader::unsignedValue(const char* flag, const std::string& text, std::uint32_t lo,
                                      std::uint32_t hi, std::uint32_t& value) const {
    if (!given(flag)) return {};
    const std::string why = parseUnsigned(text, lo, hi, value);
    return why.empty() ? why : bad(flag, text, why);
}

std::string FlagReader::floatValue(const char* flag, const std::string& text, bool positive,
                                   float& value) const {
    if (!given(flag)) return {};
    float v = 0.0f;
    if (std::string why = parseFloat(text, v); !why.empty()) return bad(flag, text, why);
    if (positive && !(v > 0.0f)) return bad(flag, text, "expected a number > 0");
    value = v;
    return {};
}

std::string FlagReader::shadowMode(const char* flag, const std::string& text,
                                   gnomon::ShadowMode& value) const {
    return choice<gnomon::ShadowMode>(flag, text,
                                      {{"off", gnomon::ShadowMode::kOff},
                                       {"hard", gnomon::ShadowMode::kHard},
                                       {"soft", gnomon::ShadowMode::kSoft}},
                                      value);
}

const char* shadowModeName(gnomon::ShadowMode mode) {
    switch (mode) {
        case gnomon::ShadowMode::kOff:
            return "off";
        case gnomon::ShadowMode::kHard:
            return "hard";
        case gnomon::ShadowMode::kSoft:
            return "soft";
    }
    return "?";
}

}  // namespace gnomon::demo
