// Writes the export benchmark's document: the benchmark's 10,000 random cubics as `bezier` curves (or N of them).
// Usage: make_cubic_document OUT.json [N]
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cubic_set.hpp"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: make_cubic_document OUT.json [N]\n");
        return 2;
    }
    const int n = argc > 2 ? std::atoi(argv[2]) : splinelab::bench::kCurveCount;
    std::string text = "{\"splinelab\": 1, \"view\": {\"min\": [0, 0], \"max\": [1000, 1000]}, \"curves\": [\n";
    auto num = [&](double v) {
        char buf[32];
        text.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    };
    const auto cs = splinelab::bench::randomCubics(n);
    for (size_t i = 0; i < cs.size(); ++i) {
        text += "  {\"kind\": \"bezier\", \"points\": [";
        for (size_t k = 0; k < 4; ++k) {
            text += k ? ", [" : "[";
            num(cs[i][k].x);
            text += ", ";
            num(cs[i][k].y);
            text += "]";
        }
        text += i + 1 < cs.size() ? "]},\n" : "]}\n";
    }
    text += "]}\n";
    FILE* f = std::fopen(argv[1], "wb");
    if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fclose(f) != 0) {
        std::fprintf(stderr, "make_cubic_document: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
