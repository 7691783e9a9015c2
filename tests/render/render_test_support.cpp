// Helpers of the render tests (see render_test_support.hpp).
#include "render_test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <sys/wait.h>

#include "platform/offscreen_context.hpp"

namespace splinelab::test {

bool ensureHeadlessContext(std::string& error) {
    static std::unique_ptr<OffscreenContext> context;
    static std::string failure;
    static bool tried = false;
    if (!tried) {
        tried = true;
        context = OffscreenContext::create(failure);
    }
    error = failure;
    return context != nullptr;
}

int runSplinelab(const std::string& args, const std::string& errFile) {
    std::string cmd = std::string("'") + SPLINELAB_EXE + "' " + args;
    cmd += errFile.empty() ? " 2>/dev/null" : " 2>'" + errFile + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string sourcePath(const std::string& relative) { return std::string(SPLINELAB_SOURCE_DIR) + "/" + relative; }

std::string buildPath(const std::string& relative) {
    const std::filesystem::path p = std::filesystem::path(SPLINELAB_BINARY_DIR) / relative;
    std::filesystem::create_directories(p.parent_path());
    return p.string();
}

ImageDiff compareImages(const RgbaImage& expected, const RgbaImage& actual, int channelThreshold) {
    ImageDiff d;
    if (expected.width != actual.width || expected.height != actual.height) {
        d.differing = std::max(expected.width * expected.height, actual.width * actual.height);
        d.share = 1;
        d.maxChannelDiff = 255;
        return d;
    }
    d.diff = expected;
    const size_t n = static_cast<size_t>(expected.width) * expected.height;
    for (size_t i = 0; i < n; ++i) {
        int m = 0;
        for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(expected.rgba[i * 4 + c]) - int(actual.rgba[i * 4 + c])));
        d.maxChannelDiff = std::max(d.maxChannelDiff, m);
        std::uint8_t* out = d.diff.rgba.data() + i * 4;
        if (m > channelThreshold) {
            ++d.differing;
            out[0] = 255, out[1] = 0, out[2] = 0, out[3] = 255;
        } else {
            for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(191 + out[c] / 4);
        }
    }
    d.share = n ? double(d.differing) / n : 0;
    return d;
}

}  // namespace splinelab::test
