#pragma once
// The files gnomon-render writes (CONTRACT.md "Output files"): their names, an up-front
// writability check (so a long render never fails at its end) and the writing itself.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gnomon/frame_output.h"

namespace gnomon::demo {

/// Light 0's mask goes to `base`; light i > 0 to the same name with "_i" before the
/// extension: masks.pgm -> masks_1.pgm, masks -> masks_1.
std::filesystem::path maskPath(const std::filesystem::path& base, std::size_t light);

enum class OutputKind { kColor, kDepth, kMask };

struct OutputRequest {
    OutputKind kind = OutputKind::kColor;
    std::string flag;  ///< the flag that asked for it, e.g. "--out-mask"
    std::filesystem::path path;
    std::size_t light = 0;  ///< kMask: which light's mask
};

/// Every file to write: colour, depth, then one mask per light.
std::vector<OutputRequest> outputRequests(const std::filesystem::path& color,
                                          const std::filesystem::path& depth,
                                          const std::filesystem::path& mask,
                                          std::size_t lightCount);

/// Whether `path` can be created or overwritten, without touching it: "" if so, else the
/// reason naming the file (directory missing or not writable, path is a directory, ...).
std::string checkWritable(const std::filesystem::path& path);

/// The first problem with `requests` (a file listed twice, or not writable) as one line
/// "flag file: reason", or "".
std::string checkOutputs(const std::vector<OutputRequest>& requests);

/// Writes the requested files from one frame's buffers; returns "" or the first error line.
std::string writeOutputs(const std::vector<OutputRequest>& requests,
                         const gnomon::FrameOutput& frame, std::uint32_t width,
                         std::uint32_t height);

}  // namespace gnomon::demo
