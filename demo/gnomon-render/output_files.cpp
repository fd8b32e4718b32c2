#include "output_files.h"

#include <unistd.h>

#include "gnomon/engine/image_io.h"

namespace gnomon::demo {

namespace fs = std::filesystem;

fs::path maskPath(const fs::path& base, std::size_t light) {
    if (light == 0) return base;
    fs::path name = base.stem();
    name += "_";
    name += std::to_string(light);
    name += base.extension();
    return base.parent_path() / name;
}

std::vector<OutputRequest> outputRequests(const fs::path& color, const fs::path& depth,
                                          const fs::path& mask, std::size_t lightCount) {
    std::vector<OutputRequest> requests;
    if (!color.empty()) requests.push_back({OutputKind::kColor, "--out-color", color, 0});
    if (!depth.empty()) requests.push_back({OutputKind::kDepth, "--out-depth", depth, 0});
    if (!mask.empty()) {
        for (std::size_t i = 0; i < lightCount; ++i) {
            requests.push_back({OutputKind::kMask, "--out-mask", maskPath(mask, i), i});
        }
    }
    return requests;
}

std::string checkWritable(const fs::path& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (fs::exists(status)) {
        if (fs::is_directory(status)) return path.string() + ": is a directory";
        if (::access(path.c_str(), W_OK) != 0) return path.string() + ": file is not writable";
        return {};
    }
    const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const fs::file_status parentStatus = fs::status(parent, ec);
    if (!fs::exists(parentStatus)) {
        return path.string() + ": directory " + parent.string() + " does not exist";
    }
    if (!fs::is_directory(parentStatus)) {
        return path.string() + ": " + parent.string() + " is not a directory";
    }
    if (::access(parent.c_str(), W_OK | X_OK) != 0) {
        return path.string() + ": directory " + parent.string() + " is not writable";
    }
    return {};
}

std::string checkOutputs(const std::vector<OutputRequest>& requests) {
    for (std::size_t i = 0; i < requests.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            // Lexical comparison is enough to catch the plain mistake of naming one file twice.
            if (requests[i].path.lexically_normal() == requests[j].path.lexically_normal()) {
                return requests[i].flag + " " + requests[i].path.string() + ": same file as " +
                       requests[j].flag;
            }
        }
        if (std::string why = checkWritable(requests[i].path); !why.empty()) {
            return requests[i].flag + " " + why;
        }
    }
    return {};
}

std::string writeOutputs(const std::vector<OutputRequest>& requests,
                         const gnomon::FrameOutput& frame, std::uint32_t width,
                         std::uint32_t height) {
    const std::size_t pixels = std::size_t{width} * height;
    for (const OutputRequest& request : requests) {
        std::string error;
        switch (request.kind) {
            case OutputKind::kColor:
                error = engine::writePng(request.path, frame.color, width, height);
                break;
            case OutputKind::kDepth:
                error = engine::writePfm(request.path, frame.depth, width, height);
                break;
            case OutputKind::kMask:
                error = engine::writePgm(
                    request.path, frame.masks ? frame.masks + request.light * pixels : nullptr,
                    width, height);
                break;
        }
        if (!error.empty()) return request.flag + " " + error;
    }
    return {};
}

}  // namespace gnomon::demo
