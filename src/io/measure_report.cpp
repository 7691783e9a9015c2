// Writing measurements: the JSON shape issue 13 fixes, and a text paragraph per curve with the same numbers.
#include "io/measure_report.hpp"

#include "io/json_text.hpp"
#include "io/number_format.hpp"

namespace splinelab {

namespace {

constexpr char kAxes[] = {'x', 'y', 'z'};

void appendPoint(std::string& out, const Point& p, int dim) {
    out += '[';
    for (int a = 0; a < dim; ++a) {
        if (a) out += ", ";
        appendShortest(out, p[a]);
    }
    out += ']';
}

void appendCurveJson(std::string& out, const Curve& c, size_t index, const CurveMeasurements& m) {
    const int dim = c.dim == 3 ? 3 : 2;
    out += "{\"index\": " + std::to_string(index) + ", \"name\": ";
    appendJsonString(out, c.name);
    out += ", \"kind\": ";
    appendJsonString(out, std::string(kindName(c.kind)));
    out += ", \"domain\": [";
    appendShortest(out, m.domain.t0);
    out += ", ";
    appendShortest(out, m.domain.t1);
    out += "], \"length\": ";
    appendShortest(out, m.length);
    out += ", \"bounds\": {\"min\": ";
    appendPoint(out, m.bounds.min, dim);
    out += ", \"max\": ";
    appendPoint(out, m.bounds.max, dim);
    out += "}, \"extrema\": [";
    for (size_t k = 0; k < m.extrema.size(); ++k) {
        const Extremum& e = m.extrema[k];
        out += k ? ", {\"t\": " : "{\"t\": ";
        appendShortest(out, e.t);
        out += ", \"axis\": \"";
        out += kAxes[e.axis];
        out += e.maximum ? "\", \"extremum\": \"max\", \"point\": " : "\", \"extremum\": \"min\", \"point\": ";
        appendPoint(out, e.point, dim);
        out += '}';
    }
    out += "], \"inflections\": [";
    for (size_t k = 0; k < m.inflections.size(); ++k) {
        out += k ? ", {\"t\": " : "{\"t\": ";
        appendShortest(out, m.inflections[k].t);
        out += ", \"point\": ";
        appendPoint(out, m.inflections[k].point, dim);
        out += '}';
    }
    out += "], \"joints\": [";
    for (size_t k = 0; k < m.joints.size(); ++k) {
        const JointContinuity& j = m.joints[k];
        out += k ? ", {\"t\": " : "{\"t\": ";
        appendShortest(out, j.t);
        out += ", \"point\": ";
        appendPoint(out, j.point, dim);
        out += ", \"continuity\": \"";
        out += continuityName(j.parametric);
        out += "\", \"geometric\": \"";
        out += geometricName(j.geometric);
        out += "\"}";
    }
    out += "], \"curvature\": ";
    if (m.curvature) {
        out += "{\"max\": ";
        appendShortest(out, m.curvature->curvature);
        out += ", \"t\": ";
        appendShortest(out, m.curvature->t);
        out += '}';
    } else {
        out += "null";
    }
    out += '}';
}

std::string pointText(const Point& p, int dim) {
    std::string s = "(";
    for (int a = 0; a < dim; ++a) {
        if (a) s += ", ";
        appendShortest(s, p[a]);
    }
    return s + ")";
}

void appendCurveText(std::string& out, const Curve& c, size_t index, const CurveMeasurements& m) {
    const int dim = c.dim == 3 ? 3 : 2;
    out += "curve " + std::to_string(index);
    if (!c.name.empty()) {
        out += ' ';
        appendJsonString(out, c.name);  // quoted and escaped: a name cannot break the paragraph
    }
    out += ": " + std::string(kindName(c.kind)) + ", " + std::to_string(dim) + "D" + (c.closed ? ", closed" : "") +
           ", t from " + formatShortest(m.domain.t0) + " to " + formatShortest(m.domain.t1) + "\n";
    out += "  length " + formatShortest(m.length) + "\n";
    out += "  bounds " + pointText(m.bounds.min, dim) + " to " + pointText(m.bounds.max, dim) + "\n";
    out += "  extrema:";
    if (m.extrema.empty()) out += " none";
    for (const Extremum& e : m.extrema)
        out += std::string("\n    ") + kAxes[e.axis] + (e.maximum ? " max" : " min") + " at t = " + formatShortest(e.t) +
               ", " + pointText(e.point, dim);
    out += "\n  inflections:";
    if (dim == 3) out += " none (a 3D curve has no signed curvature)";
    else if (m.inflections.empty()) out += " none";
    for (const Inflection& f : m.inflections) out += "\n    t = " + formatShortest(f.t) + ", " + pointText(f.point, dim);
    out += "\n  joints:";
    if (m.joints.empty()) out += " none";
    for (const JointContinuity& j : m.joints)
        out += "\n    t = " + formatShortest(j.t) + ", " + pointText(j.point, dim) + ": " +
               std::string(continuityName(j.parametric)) + ", " + std::string(geometricName(j.geometric));
    out += "\n  max curvature: ";
    if (m.curvature)
        out += formatShortest(m.curvature->curvature) + " at t = " + formatShortest(m.curvature->t);
    else
        out += "unbounded (the speed is zero somewhere: a cusp)";
    out += "\n";
}

}  // namespace

std::string measureReportJson(const Document& doc, std::span<const size_t> which) {
    std::string out = "{\"splinelab_measure\": 1,\n \"curves\": [";
    for (size_t k = 0; k < which.size(); ++k) {
        out += k ? ",\n  " : "\n  ";
        const Curve& c = doc.curves[which[k]];
        appendCurveJson(out, c, which[k], measureCurve(c));
    }
    out += which.empty() ? "]}\n" : "\n]}\n";
    return out;
}

std::string measureReportText(const Document& doc, std::span<const size_t> which) {
    std::string out;
    for (size_t k = 0; k < which.size(); ++k) {
        if (k) out += '\n';
        const Curve& c = doc.curves[which[k]];
        appendCurveText(out, c, which[k], measureCurve(c));
    }
    if (which.empty()) out = "no curves\n";
    return out;
}

}  // namespace splinelab
