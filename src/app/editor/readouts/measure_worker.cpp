// Measuring off the frame: one worker thread's job at a time, the last measurements of each curve kept.
#include "editor/readouts/measure_worker.hpp"

namespace splinelab {

MeasuredCurve measureForEditor(const Curve& c) {
    const auto start = std::chrono::steady_clock::now();
    MeasuredCurve m;
    m.curve = c;
    if (!curveProblem(c)) m.measurements = measureCurve(c);
    m.marks = std::make_shared<const MeasureMarks>(measureMarks(c, m.measurements));
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return m;
}

MeasureWorker::MeasureWorker(Measure measure) : measure_(std::move(measure)) {}

MeasureWorker::~MeasureWorker() {
    if (job_) job_->result.wait();
}

void MeasureWorker::beginFrame(std::chrono::milliseconds budget) { until_ = std::chrono::steady_clock::now() + budget; }

void MeasureWorker::collect() {
    done_[job_->tag] = std::make_shared<const MeasuredCurve>(job_->result.get());
    job_.reset();
    ++generation_;
}

MeasureWorker::Answer MeasureWorker::get(const Curve& c, int tag, bool untilMeasured) {
    using Clock = std::chrono::steady_clock;
    auto exact = [&]() -> std::shared_ptr<const MeasuredCurve> {
        const auto it = done_.find(tag);
        if (it != done_.end() && it->second->curve == c) return it->second;
        for (const auto& [other, m] : done_)  // the same curve under another index (one above it was deleted)
            if (other != tag && m->curve == c) return done_[tag] = m;
        return nullptr;
    };
    for (;;) {
        if (job_ && job_->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready) collect();
        if (auto m = exact()) return {std::move(m), true, generation_};
        if (!job_) {
            const auto last = done_.find(tag);
            job_ = Job{tag, std::async(std::launch::async, measure_, c), Clock::now(),
                       last != done_.end() ? last->second->seconds : 0.0};
            ++started_;
        }
        // Wait only for a job that can end in the frame's budget: a long curve's would only hold the frame up.
        const auto expectedEnd = job_->started + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(job_->expectedSeconds));
        if (untilMeasured) job_->result.wait();
        else if (expectedEnd > until_ || job_->result.wait_until(until_) != std::future_status::ready) break;
    }
    Answer a;
    a.generation = generation_;
    if (const auto it = done_.find(tag);
        it != done_.end() && it->second->curve.name == c.name && it->second->curve.kind == c.kind)
        a.measured = it->second;
    return a;
}

std::vector<CurveMarks> measureLayerMarks(const EditorState& s, MeasureWorker& worker) {
    const Layers& L = s.style.layers;
    std::vector<CurveMarks> out;
    if (!(L.bounds || L.extrema || L.inflections)) return out;
    out.resize(s.doc.curves.size());
    for (size_t i = 0; i < out.size(); ++i) {
        const Curve& c = s.doc.curves[i];
        if (c.hidden || !measureMarked(s.focus.selection, static_cast<int>(i))) continue;
        const MeasureWorker::Answer a = worker.get(c, static_cast<int>(i));
        if (a.measured) out[i] = {a.measured->marks, !a.current};
    }
    return out;
}

}  // namespace splinelab
