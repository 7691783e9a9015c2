// Shared helpers of the render tests: a headless context per process, image comparison, running the CLI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/png.hpp"

namespace splinelab::test {

// Creates the OSMesa context once per process (tests run in one thread) and keeps it current.
bool ensureHeadlessContext(std::string& error);

// Runs `splinelab <args>` through the shell; returns its exit status. stderr goes to errFile when given.
int runSplinelab(const std::string& args, const std::string& errFile = "");
std::string readText(const std::string& path);

std::string sourcePath(const std::string& relative);  // under the source tree
std::string buildPath(const std::string& relative);   // under the build tree (folders created)

struct ImageDiff {
    int differing = 0;      // pixels whose largest channel difference exceeds the threshold
    int maxChannelDiff = 0;
    double share = 0;       // differing / all pixels
    RgbaImage diff;         // differing pixels red over a faded copy of the expected image
};
ImageDiff compareImages(const RgbaImage& expected, const RgbaImage& actual, int channelThreshold);

inline const std::uint8_t* pixel(const RgbaImage& img, int col, int row) {
    return img.rgba.data() + (static_cast<size_t>(row) * img.width + col) * 4;
}

}  // namespace splinelab::test
