// Measuring off the frame: measureCurve of the editor's curves on a worker thread, for the Measure panel and the
// bounds, extrema and inflections layers alike (one home), so that no frame waits for a long curve.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "curves/measure.hpp"
#include "editor/model/editor_state.hpp"
#include "render/scene_geometry.hpp"

namespace splinelab {

// How long a frame of the window may wait for measurements, in all: small curves are then exact in the frame
// they change in, and a long curve's drag is never held up by more than this.
inline constexpr std::chrono::milliseconds kMeasureBudget{4};

// What a curve measures, as the panel and the layers read it.
struct MeasuredCurve {
    Curve curve;                                // the version measured
    CurveMeasurements measurements;             // measureCurve(curve) (empty for an invalid curve)
    std::shared_ptr<const MeasureMarks> marks;  // measureMarks(curve, measurements): the layers' marks
    double seconds = 0;                         // how long measuring took
};
MeasuredCurve measureForEditor(const Curve& c);  // all of it, here and now

// One job at a time on a worker thread; the last measurements of each curve (by its index) are kept, so that a
// frame shows them, marked stale, while a changed curve is measured again.
class MeasureWorker {
public:
    struct Answer {
        std::shared_ptr<const MeasuredCurve> measured;  // of c, or of its version measured last (nullptr: none yet)
        bool current = false;                           // measured is of c exactly
        unsigned generation = 0;                        // counts the measurements made: new ones, new number
    };
    using Measure = std::function<MeasuredCurve(const Curve&)>;  // run on the worker thread
    explicit MeasureWorker(Measure measure = measureForEditor);
    ~MeasureWorker();  // waits for the job in flight
    MeasureWorker(const MeasureWorker&) = delete;
    MeasureWorker& operator=(const MeasureWorker&) = delete;

    // Starts a frame: until the next call, get waits for measurements at most `budget` in all (nothing before the
    // first call).
    void beginFrame(std::chrono::milliseconds budget);
    // The measurements of c, the curve its caller calls `tag` (its index in the document): at once if made already;
    // otherwise c is measured on the worker (after the job in flight, if any) and they are waited for within the
    // frame's budget, but only when they can come in it (a curve that took longer last time is not waited for);
    // failing that, the last measurements of curve `tag` (stale: not current), if they are of a version of the same
    // curve (its name and kind). untilMeasured: wait for them however long it takes (headless pictures).
    Answer get(const Curve& c, int tag, bool untilMeasured = false);
    bool busy() const { return job_.has_value(); }  // a job in flight: the window should come back for its end
    int jobsStarted() const { return started_; }

private:
    struct Job {
        int tag = -1;
        std::future<MeasuredCurve> result;
        std::chrono::steady_clock::time_point started;
        double expectedSeconds = 0;  // the last measuring of that curve took this long
    };
    void collect();  // the job's end into done_
    Measure measure_;
    std::map<int, std::shared_ptr<const MeasuredCurve>> done_;
    std::optional<Job> job_;
    std::chrono::steady_clock::time_point until_{};
    unsigned generation_ = 0;
    int started_ = 0;
};

// The measure layers' marks of this frame, one per curve (buildSceneGeometry's `marks`): from the worker, for the
// curves the layers mark (measureMarked); stale ones while those curves are measured again; none when no measure
// layer is on. Never measures on the caller's thread.
std::vector<CurveMarks> measureLayerMarks(const EditorState& s, MeasureWorker& worker);

}  // namespace splinelab
